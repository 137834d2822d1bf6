#pragma once
// Parameters of the planning model (the paper's dynamic bicycle model) and their loader.
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/settings_table.hpp"

namespace codrive::model {

/// A parameter no file has set. The parameters describe one car and have no meaningful default:
/// they come from a vehicle file (config/vehicle.yaml is the bundled car), and validate()
/// rejects a set with any parameter left unset.
inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

/// Simplified Magic Formula of one axle, F_y / F_N = D sin(C atan(B alpha)) (the paper's (2)).
struct AxleTyre {
  double b_1 = kUnset;                ///< stiffness factor B (per rad)
  double c_1 = kUnset;                ///< shape factor C
  double d_1 = kUnset;                ///< peak friction coefficient D
};

struct VehicleParams {
  // chassis
  double mass_kg = kUnset;
  double yaw_inertia_kgm2 = kUnset;
  double lf_m = kUnset;               ///< CoG to front axle
  double lr_m = kUnset;               ///< CoG to rear axle
  double corner_length_m = kUnset;    ///< L_c of the track constraint (3)
  double corner_width_m = kUnset;     ///< W_c of the track constraint (3)
  double wheel_radius_m = kUnset;
  double wheel_inertia_kgm2 = kUnset; ///< per wheel
  double track_width_m = kUnset;
  double cog_height_m = kUnset;
  // tyre: simplified Pacejka per axle, normalised by the axle load
  AxleTyre tyre_front;
  AxleTyre tyre_rear;
  // aero and resistance
  double lift_coeff_ns2pm2 = kUnset;  ///< downforce = C_l v_x^2
  double drag_coeff_ns2pm2 = kUnset;  ///< drag = C_d v_x^2
  double rolling_resistance_n = kUnset;
  // limits (box constraints A of the paper)
  double fm_max_n = kUnset;           ///< motor force per axle
  double fm_min_n = kUnset;
  double power_max_w = kUnset;        ///< all four motors together (accumulator)
  double motor_power_max_w = kUnset;  ///< one motor
  double delta_max_rad = kUnset;
  double dfm_max_nps = kUnset;
  double ddelta_max_radps = kUnset;
  double mtv_max_nm = kUnset;
  // friction ellipse (4)
  double ellipse_rho_long = kUnset;
  double ellipse_lambda = kUnset;

  static constexpr double kGravity_mps2 = 9.81;
  double wheelbase_m() const { return lf_m + lr_m; }
};

/// Reads the planning-model sections of a vehicle file (chassis, tyre, aero, limits,
/// friction_ellipse). The `sim` section is left to the simulator's loader. Every key is
/// required, checked for range and unknown/duplicate keys; errors are InputError(file, line).
VehicleParams loadVehicleParams(const std::string& path);
/// The same from a vehicle file already read (`path` names it in errors).
VehicleParams vehicleParamsFrom(const YAML::Node& doc, const std::string& path);
/// The keys of the vehicle file's planning sections (chassis, tyre, aero, limits, friction_ellipse).
const core::SettingsTable<VehicleParams>& vehicleParamsTable();

/// Every parameter set (finite) and the cross-checks between them (e.g. the body encloses the
/// wheels); throws InputError naming `file` and the key.
void validate(const VehicleParams& p, const std::string& file);

/// Every parameter with its key in the vehicle file ("chassis.mass_kg", ...), in file order (the table's).
std::vector<std::pair<std::string, double>> parameterList(const VehicleParams& p);

}  // namespace codrive::model
