#include "model/vehicle_params.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/yaml_strict.hpp"

namespace codrive::model {
namespace {

AxleTyre readAxleTyre(core::YamlSection s) {
  AxleTyre t;
  t.b_1 = s.number("pacejka_b_1", 0.01, 1e3);
  t.c_1 = s.number("pacejka_c_1", 0.01, 2.0);
  t.d_1 = s.number("pacejka_d_1", 0.01, 5.0);
  s.finish();
  return t;
}

}  // namespace

VehicleParams loadVehicleParams(const std::string& path) { return vehicleParamsFrom(core::loadYamlFile(path), path); }

VehicleParams vehicleParamsFrom(const YAML::Node& doc, const std::string& path) {
  core::YamlSection root(doc, path, "");
  VehicleParams p;
  {
    auto s = root.section("chassis");
    p.mass_kg = s.number("mass_kg", 1.0, 1e5);
    p.yaw_inertia_kgm2 = s.number("yaw_inertia_kgm2", 1e-3, 1e6);
    p.lf_m = s.number("lf_m", 0.0, 20.0);
    p.lr_m = s.number("lr_m", 0.0, 20.0);
    p.corner_length_m = s.number("corner_length_m", 0.0, 20.0);
    p.corner_width_m = s.number("corner_width_m", 0.0, 10.0);
    p.wheel_radius_m = s.number("wheel_radius_m", 0.01, 5.0);
    p.wheel_inertia_kgm2 = s.number("wheel_inertia_kgm2", 0.0, 1e3);
    p.track_width_m = s.number("track_width_m", 0.05, 10.0);
    p.cog_height_m = s.number("cog_height_m", 0.0, 10.0);
    s.finish();
  }
  {
    auto s = root.section("tyre");
    p.tyre_front = readAxleTyre(s.section("front"));
    p.tyre_rear = readAxleTyre(s.section("rear"));
    s.finish();
  }
  {
    auto s = root.section("aero");
    p.lift_coeff_ns2pm2 = s.number("lift_coeff_ns2pm2", 0.0, 1e3);
    p.drag_coeff_ns2pm2 = s.number("drag_coeff_ns2pm2", 0.0, 1e3);
    p.rolling_resistance_n = s.number("rolling_resistance_n", 0.0, 1e5);
    s.finish();
  }
  {
    auto s = root.section("limits");
    p.fm_max_n = s.number("fm_max_n", 1.0, 1e6);
    p.fm_min_n = s.number("fm_min_n", -1e6, 0.0);
    p.power_max_w = s.number("power_max_w", 1.0, 1e8);
    p.motor_power_max_w = s.number("motor_power_max_w", 1.0, 1e8);
    p.delta_max_rad = s.number("delta_max_rad", 1e-3, 1.2);
    p.dfm_max_nps = s.number("dfm_max_nps", 1.0, 1e8);
    p.ddelta_max_radps = s.number("ddelta_max_radps", 1e-3, 100.0);
    p.mtv_max_nm = s.number("mtv_max_nm", 0.0, 1e6);
    s.finish();
  }
  {
    auto s = root.section("friction_ellipse");
    p.ellipse_rho_long = s.number("rho_long_1", 0.01, 100.0);
    p.ellipse_lambda = s.number("lambda_1", 0.01, 1.5);
    s.finish();
  }
  root.skip("sim");
  root.finish();
  validate(p, path);
  return p;
}

std::vector<std::pair<std::string, double>> parameterList(const VehicleParams& p) {
  return {{"chassis.mass_kg", p.mass_kg},
          {"chassis.yaw_inertia_kgm2", p.yaw_inertia_kgm2},
          {"chassis.lf_m", p.lf_m},
          {"chassis.lr_m", p.lr_m},
          {"chassis.corner_length_m", p.corner_length_m},
          {"chassis.corner_width_m", p.corner_width_m},
          {"chassis.wheel_radius_m", p.wheel_radius_m},
          {"chassis.wheel_inertia_kgm2", p.wheel_inertia_kgm2},
          {"chassis.track_width_m", p.track_width_m},
          {"chassis.cog_height_m", p.cog_height_m},
          {"tyre.front.pacejka_b_1", p.tyre_front.b_1},
          {"tyre.front.pacejka_c_1", p.tyre_front.c_1},
          {"tyre.front.pacejka_d_1", p.tyre_front.d_1},
          {"tyre.rear.pacejka_b_1", p.tyre_rear.b_1},
          {"tyre.rear.pacejka_c_1", p.tyre_rear.c_1},
          {"tyre.rear.pacejka_d_1", p.tyre_rear.d_1},
          {"aero.lift_coeff_ns2pm2", p.lift_coeff_ns2pm2},
          {"aero.drag_coeff_ns2pm2", p.drag_coeff_ns2pm2},
          {"aero.rolling_resistance_n", p.rolling_resistance_n},
          {"limits.fm_max_n", p.fm_max_n},
          {"limits.fm_min_n", p.fm_min_n},
          {"limits.power_max_w", p.power_max_w},
          {"limits.motor_power_max_w", p.motor_power_max_w},
          {"limits.delta_max_rad", p.delta_max_rad},
          {"limits.dfm_max_nps", p.dfm_max_nps},
          {"limits.ddelta_max_radps", p.ddelta_max_radps},
          {"limits.mtv_max_nm", p.mtv_max_nm},
          {"friction_ellipse.rho_long_1", p.ellipse_rho_long},
          {"friction_ellipse.lambda_1", p.ellipse_lambda}};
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
