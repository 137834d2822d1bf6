#include "model/vehicle_params.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/yaml_strict.hpp"

namespace codrive::model {

const core::SettingsTable<VehicleParams>& vehicleParamsTable() {
  using S = VehicleParams;
  static const core::SettingsTable<S> table = {
      {"chassis.mass_kg", "kg", 1.0, 1e5, [](S& s) -> auto& { return s.mass_kg; }},
      {"chassis.yaw_inertia_kgm2", "kg m^2", 1e-3, 1e6, [](S& s) -> auto& { return s.yaw_inertia_kgm2; }},
      {"chassis.lf_m", "m", 0.0, 20.0, [](S& s) -> auto& { return s.lf_m; }},
      {"chassis.lr_m", "m", 0.0, 20.0, [](S& s) -> auto& { return s.lr_m; }},
      {"chassis.corner_length_m", "m", 0.0, 20.0, [](S& s) -> auto& { return s.corner_length_m; }},
      {"chassis.corner_width_m", "m", 0.0, 10.0, [](S& s) -> auto& { return s.corner_width_m; }},
      {"chassis.wheel_radius_m", "m", 0.01, 5.0, [](S& s) -> auto& { return s.wheel_radius_m; }},
      {"chassis.wheel_inertia_kgm2", "kg m^2", 0.0, 1e3, [](S& s) -> auto& { return s.wheel_inertia_kgm2; }},
      {"chassis.track_width_m", "m", 0.05, 10.0, [](S& s) -> auto& { return s.track_width_m; }},
      {"chassis.cog_height_m", "m", 0.0, 10.0, [](S& s) -> auto& { return s.cog_height_m; }},
      // the same ranges for both axles; B multiplies the slip angle (the key's _1: per radian)
      {"tyre.front.pacejka_b_1", "1/rad", 0.01, 1e3, [](S& s) -> auto& { return s.tyre_front.b_1; }},
      {"tyre.front.pacejka_c_1", "1", 0.01, 2.0, [](S& s) -> auto& { return s.tyre_front.c_1; }},
      {"tyre.front.pacejka_d_1", "1", 0.01, 5.0, [](S& s) -> auto& { return s.tyre_front.d_1; }},
      {"tyre.rear.pacejka_b_1", "1/rad", 0.01, 1e3, [](S& s) -> auto& { return s.tyre_rear.b_1; }},
      {"tyre.rear.pacejka_c_1", "1", 0.01, 2.0, [](S& s) -> auto& { return s.tyre_rear.c_1; }},
      {"tyre.rear.pacejka_d_1", "1", 0.01, 5.0, [](S& s) -> auto& { return s.tyre_rear.d_1; }},
      {"aero.lift_coeff_ns2pm2", "N s^2/m^2", 0.0, 1e3, [](S& s) -> auto& { return s.lift_coeff_ns2pm2; }},
      {"aero.drag_coeff_ns2pm2", "N s^2/m^2", 0.0, 1e3, [](S& s) -> auto& { return s.drag_coeff_ns2pm2; }},
      {"aero.rolling_resistance_n", "N", 0.0, 1e5, [](S& s) -> auto& { return s.rolling_resistance_n; }},
      {"limits.fm_max_n", "N", 1.0, 1e6, [](S& s) -> auto& { return s.fm_max_n; }},
      {"limits.fm_min_n", "N", -1e6, 0.0, [](S& s) -> auto& { return s.fm_min_n; }},
      {"limits.power_max_w", "W", 1.0, 1e8, [](S& s) -> auto& { return s.power_max_w; }},
      {"limits.motor_power_max_w", "W", 1.0, 1e8, [](S& s) -> auto& { return s.motor_power_max_w; }},
      {"limits.delta_max_rad", "rad", 1e-3, 1.2, [](S& s) -> auto& { return s.delta_max_rad; }},
      {"limits.dfm_max_nps", "N/s", 1.0, 1e8, [](S& s) -> auto& { return s.dfm_max_nps; }},
      {"limits.ddelta_max_radps", "rad/s", 1e-3, 100.0, [](S& s) -> auto& { return s.ddelta_max_radps; }},
      {"limits.mtv_max_nm", "N m", 0.0, 1e6, [](S& s) -> auto& { return s.mtv_max_nm; }},
      {"friction_ellipse.rho_long_1", "1", 0.01, 100.0, [](S& s) -> auto& { return s.ellipse_rho_long; }},
      {"friction_ellipse.lambda_1", "1", 0.01, 1.5, [](S& s) -> auto& { return s.ellipse_lambda; }},
  };
  return table;
}

VehicleParams loadVehicleParams(const std::string& path) { return vehicleParamsFrom(core::loadYamlFile(path), path); }

VehicleParams vehicleParamsFrom(const YAML::Node& doc, const std::string& path) {
  core::YamlSection root(doc, path, "");
  VehicleParams p;
  core::loadSettings(vehicleParamsTable(), root, p);
  root.skip("sim");  // the simulator's (sim::carParamsTable)
  root.finish();
  validate(p, path);
  return p;
}

std::vector<std::pair<std::string, double>> parameterList(const VehicleParams& p) {
  VehicleParams values = p;  // the table's references are to a mutable struct
  std::vector<std::pair<std::string, double>> list;
  for (const core::Setting<VehicleParams>& k : vehicleParamsTable()) list.emplace_back(k.key, k.number(values));
  return list;
}

void validate(const VehicleParams& p, const std::string& file) {
  for (const auto& [key, value] : parameterList(p))
    if (!std::isfinite(value)) throw InputError(file, 0, key + " is not set (or not finite)");
  if (p.lf_m + p.lr_m <= 1e-3) throw InputError(file, 0, "chassis.lf_m + chassis.lr_m must be positive");
  if (p.corner_length_m < p.lf_m * 0.5 && p.corner_length_m < p.lr_m * 0.5)
    throw InputError(file, 0, "chassis.corner_length_m is shorter than half the axle distance: the body cannot enclose the wheels");
  if (p.corner_width_m < p.track_width_m * 0.25)
    throw InputError(file, 0, "chassis.corner_width_m is implausibly small for chassis.track_width_m");
  if (p.tyre_front.d_1 * VehicleParams::kGravity_mps2 > 100.0)
    throw InputError(file, 0, "tyre.front.pacejka_d_1 gives an impossible grip");
  if (p.tyre_rear.d_1 * VehicleParams::kGravity_mps2 > 100.0)
    throw InputError(file, 0, "tyre.rear.pacejka_d_1 gives an impossible grip");
}

}  // namespace codrive::model
