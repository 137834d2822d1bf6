#pragma once
// Parameters of the planning model (the paper's dynamic bicycle model) and their loader.
#include <string>

namespace codrive::model {

/// Simplified Magic Formula of one axle, F_y / F_N = D sin(C atan(B alpha)) (the paper's (2)).
struct AxleTyre {
  double b_1 = 12.56;  ///< stiffness factor B (per rad)
  double c_1 = 1.38;   ///< shape factor C
  double d_1 = 1.60;   ///< peak friction coefficient D
};

struct VehicleParams {
  // chassis
  double mass_kg = 190.0;
  double yaw_inertia_kgm2 = 110.0;
  double lf_m = 0.765;             ///< CoG to front axle
  double lr_m = 0.765;             ///< CoG to rear axle
  double corner_length_m = 1.45;   ///< L_c of the track constraint (3)
  double corner_width_m = 0.70;    ///< W_c of the track constraint (3)
  double wheel_radius_m = 0.231;
  double wheel_inertia_kgm2 = 0.4; ///< per wheel
  double track_width_m = 1.2;
  double cog_height_m = 0.262;
  // tyre: simplified Pacejka per axle, normalised by the axle load
  AxleTyre tyre_front;
  AxleTyre tyre_rear;
  // aero and resistance
  double lift_coeff_ns2pm2 = 1.9032;  ///< downforce = C_l v_x^2
  double drag_coeff_ns2pm2 = 0.7;     ///< drag = C_d v_x^2
  double rolling_resistance_n = 180.0;
  // limits (box constraints A of the paper)
  double fm_max_n = 3246.0;           ///< motor force per axle
  double fm_min_n = -3246.0;
  double power_max_w = 80000.0;       ///< all four motors together (accumulator)
  double motor_power_max_w = 38400.0; ///< one motor
  double delta_max_rad = 0.5;
  double dfm_max_nps = 30000.0;
  double ddelta_max_radps = 1.0;
  double mtv_max_nm = 1500.0;
  // friction ellipse (4)
  double ellipse_rho_long = 1.0;
  double ellipse_lambda = 0.95;

  static constexpr double kGravity_mps2 = 9.81;
  double wheelbase_m() const { return lf_m + lr_m; }
};

/// Reads the planning-model sections of a vehicle file (chassis, tyre, aero, limits,
/// friction_ellipse). The `sim` section is left to the simulator's loader. Every key is
/// required, checked for range and unknown/duplicate keys; errors are InputError(file, line).
VehicleParams loadVehicleParams(const std::string& path);

/// Cross-checks between parameters (e.g. fm_min < fm_max); throws InputError naming `file`.
void validate(const VehicleParams& p, const std::string& file);

}  // namespace codrive::model
