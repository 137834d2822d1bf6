#pragma once
// Nominal vehicle data the low-level controllers need: the planning model's view of the car
// (llcVehicleFrom); the gains file holds tuning only.
#include "control/unset.hpp"
#include "control/wheel_geometry.hpp"
#include "model/vehicle_params.hpp"

namespace codrive::control {

struct LlcVehicle {
  double mass_kg = kUnset;
  double lf_m = kUnset;                 ///< CoG to front axle
  double lr_m = kUnset;                 ///< CoG to rear axle
  double track_width_m = kUnset;
  double cog_height_m = kUnset;
  double wheel_radius_m = kUnset;
  double wheel_inertia_kgm2 = kUnset;   ///< per wheel, incl. motor
  double lift_coeff_ns2pm2 = kUnset;    ///< downforce = C_l v^2
  double drag_coeff_ns2pm2 = kUnset;    ///< drag = C_d v^2
  double rolling_resistance_n = kUnset; ///< whole car
  double torque_max_nm = kUnset;        ///< per wheel, drive and regen
  double power_max_w = kUnset;          ///< per motor
  double delta_max_rad = kUnset;        ///< road-wheel steering limit
  double gravity_mps2 = 9.81;

  double wheelbase_m() const { return lf_m + lr_m; }
  /// Mass seen by a longitudinal force: chassis plus the four wheels' rotational inertia.
  double equivalentMass_kg() const {
    return mass_kg + 4.0 * wheel_inertia_kgm2 / (wheel_radius_m * wheel_radius_m);
  }
  WheelGeometry geometry() const { return WheelGeometry{lf_m, lr_m, track_width_m}; }
};

/// What the controllers know of the car: the planning model's data (the vehicle file's planning
/// sections); torque limit per wheel from the axle force limit.
LlcVehicle llcVehicleFrom(const model::VehicleParams& p);

/// Throws InputError naming the first field that is non-finite or outside a plausible range.
void validateLlcVehicle(const LlcVehicle& vehicle);

}  // namespace codrive::control
