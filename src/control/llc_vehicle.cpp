#include "control/llc_vehicle.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace codrive::control {
namespace {

void requireRange(double value, double lo, double hi, const char* name) {
  if (!std::isfinite(value) || value <= lo || value > hi) {
    throw InputError("", 0,
                     std::string("LLC vehicle data: ") + name + " must be in (" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                         std::to_string(value));
  }
}

void requireNonNegative(double value, double hi, const char* name) {
  if (!std::isfinite(value) || value < 0.0 || value > hi) {
    throw InputError("", 0,
                     std::string("LLC vehicle data: ") + name + " must be in [0, " +
                         std::to_string(hi) + "], got " + std::to_string(value));
  }
}

}  // namespace

LlcVehicle llcVehicleFrom(const model::VehicleParams& p) {
  LlcVehicle v;
  v.mass_kg = p.mass_kg;
  v.lf_m = p.lf_m;
  v.lr_m = p.lr_m;
  v.track_width_m = p.track_width_m;
  v.cog_height_m = p.cog_height_m;
  v.wheel_radius_m = p.wheel_radius_m;
  v.wheel_inertia_kgm2 = p.wheel_inertia_kgm2;
  v.lift_coeff_ns2pm2 = p.lift_coeff_ns2pm2;
  v.drag_coeff_ns2pm2 = p.drag_coeff_ns2pm2;
  v.rolling_resistance_n = p.rolling_resistance_n;
  v.torque_max_nm = p.fm_max_n * p.wheel_radius_m / 2.0;
  v.power_max_w = p.motor_power_max_w;
  v.delta_max_rad = p.delta_max_rad;
  return v;
}

void validateLlcVehicle(const LlcVehicle& v) {
  requireRange(v.mass_kg, 0.0, 1e5, "mass_kg");
  requireRange(v.lf_m, 0.0, 20.0, "lf_m");
  requireRange(v.lr_m, 0.0, 20.0, "lr_m");
  requireRange(v.track_width_m, 0.0, 10.0, "track_width_m");
  requireRange(v.cog_height_m, 0.0, 5.0, "cog_height_m");
  requireRange(v.wheel_radius_m, 0.0, 5.0, "wheel_radius_m");
  requireRange(v.wheel_inertia_kgm2, 0.0, 1e3, "wheel_inertia_kgm2");
  requireNonNegative(v.lift_coeff_ns2pm2, 1e4, "lift_coeff_ns2pm2");
  requireNonNegative(v.drag_coeff_ns2pm2, 1e4, "drag_coeff_ns2pm2");
  requireNonNegative(v.rolling_resistance_n, 1e6, "rolling_resistance_n");
  requireRange(v.torque_max_nm, 0.0, 1e5, "torque_max_nm");
  requireRange(v.power_max_w, 0.0, 1e8, "power_max_w");
  requireRange(v.delta_max_rad, 0.0, 1.5, "delta_max_rad");
  requireRange(v.gravity_mps2, 0.0, 100.0, "gravity_mps2");
}

}  // namespace codrive::control
