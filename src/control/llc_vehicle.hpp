#pragma once
// Nominal vehicle data the low-level controllers need. The caller fills it (the closed loop from
// the vehicle file); the gains file holds tuning only.
#include "control/wheel_geometry.hpp"

namespace codrive::control {

struct LlcVehicle {
  double mass_kg = 190.0;
  double lf_m = 0.765;                  ///< CoG to front axle
  double lr_m = 0.765;                  ///< CoG to rear axle
  double track_width_m = 1.2;
  double cog_height_m = 0.262;
  double wheel_radius_m = 0.231;
  double wheel_inertia_kgm2 = 0.4;      ///< per wheel, incl. motor
  double lift_coeff_ns2pm2 = 1.9032;    ///< downforce = C_l v^2
  double drag_coeff_ns2pm2 = 0.7;       ///< drag = C_d v^2
  double rolling_resistance_n = 180.0;  ///< whole car
  double torque_max_nm = 375.0;         ///< per wheel, drive and regen
  double power_max_w = 38400.0;         ///< per motor
  double delta_max_rad = 0.5;           ///< road-wheel steering limit
  double gravity_mps2 = 9.81;

  double wheelbase_m() const { return lf_m + lr_m; }
  /// Mass seen by a longitudinal force: chassis plus the four wheels' rotational inertia.
  double equivalentMass_kg() const {
    return mass_kg + 4.0 * wheel_inertia_kgm2 / (wheel_radius_m * wheel_radius_m);
  }
  WheelGeometry geometry() const { return WheelGeometry{lf_m, lr_m, track_width_m}; }
};

/// Throws InputError naming the first field that is non-finite or outside a plausible range.
void validateLlcVehicle(const LlcVehicle& vehicle);

}  // namespace codrive::control
