// Loader of the simulator's `sim:` section. Every key is required and range-checked; the ranges
// reject absurd magnitudes as well as signs that make no physical sense.
#include <cmath>

#include "core/error.hpp"
#include "core/yaml_strict.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::sim {
namespace {

MagicFormulaParams readMagicFormula(core::YamlSection s) {
  MagicFormulaParams p;
  p.b_1 = s.number("b_1", 0.1, 100.0);
  // C in (1, 2): the curve has a peak and stays positive beyond it.
  p.c_1 = s.number("c_1", 1.0001, 1.9999);
  p.d_1 = s.number("d_1", 0.1, 5.0);
  p.e_1 = s.number("e_1", -10.0, 0.99);
  s.finish();
  return p;
}

}  // namespace

CarParams loadCarParams(const std::string& vehicle_yaml) {
  return carParamsFrom(core::loadYamlFile(vehicle_yaml), vehicle_yaml);
}

CarParams carParamsFrom(const YAML::Node& doc, const std::string& vehicle_yaml) {
  core::YamlSection root(doc, vehicle_yaml, "");
  core::YamlSection sim = root.section("sim");
  CarParams p;
  {
    auto s = sim.section("chassis");
    p.chassis.mass_kg = s.number("mass_kg", 1.0, 1e5);
    p.chassis.yaw_inertia_kgm2 = s.number("yaw_inertia_kgm2", 0.01, 1e6);
    p.chassis.lf_m = s.number("lf_m", 0.01, 20.0);
    p.chassis.lr_m = s.number("lr_m", 0.01, 20.0);
    p.chassis.track_front_m = s.number("track_front_m", 0.05, 10.0);
    p.chassis.track_rear_m = s.number("track_rear_m", 0.05, 10.0);
    p.chassis.cog_height_m = s.number("cog_height_m", 0.0, 10.0);
    s.finish();
  }
  {
    auto s = sim.section("wheels");
    p.wheels.radius_m = s.number("radius_m", 0.01, 5.0);
    p.wheels.inertia_kgm2 = s.number("inertia_kgm2", 1e-4, 1e3);
    s.finish();
  }
  {
    auto s = sim.section("suspension");
    SuspensionParams& q = p.suspension;
    q.unsprung_mass_kg = s.number("unsprung_mass_kg", 0.0, 1e5);
    if (!(q.unsprung_mass_kg < 0.8 * p.chassis.mass_kg))
      throw InputError(vehicle_yaml, s.lineOf("unsprung_mass_kg"),
                       "'sim.suspension.unsprung_mass_kg' must be below 80 % of sim.chassis.mass_kg");
    q.roll_inertia_kgm2 = s.number("roll_inertia_kgm2", 0.01, 1e6);
    q.pitch_inertia_kgm2 = s.number("pitch_inertia_kgm2", 0.01, 1e6);
    q.roll_stiffness_front_nm_per_deg = s.number("roll_stiffness_front_nm_per_deg", 0.0, 1e6);
    q.roll_stiffness_rear_nm_per_deg = s.number("roll_stiffness_rear_nm_per_deg", 0.0, 1e6);
    if (!(q.roll_stiffness_front_nm_per_deg + q.roll_stiffness_rear_nm_per_deg >= 1.0))
      throw InputError(vehicle_yaml, s.lineOf("roll_stiffness_rear_nm_per_deg"),
                       "'sim.suspension' roll stiffness of both axles together must be at least 1 N m/deg");
    q.roll_damping_ratio_1 = s.number("roll_damping_ratio_1", 0.0, 10.0);
    q.pitch_stiffness_nm_per_deg = s.number("pitch_stiffness_nm_per_deg", 1.0, 1e7);
    q.pitch_damping_ratio_1 = s.number("pitch_damping_ratio_1", 0.0, 10.0);
    // Roll and pitch centres between the ground and the CoG.
    const double h = p.chassis.cog_height_m;
    q.roll_centre_height_front_m = s.number("roll_centre_height_front_m", 0.0, h);
    q.roll_centre_height_rear_m = s.number("roll_centre_height_rear_m", 0.0, h);
    q.pitch_centre_height_m = s.number("pitch_centre_height_m", 0.0, h);
    s.finish();
  }
  {
    auto s = sim.section("aero");
    p.aero.drag_coeff_ns2pm2 = s.number("drag_coeff_ns2pm2", 0.0, 1e3);
    p.aero.lift_coeff_ns2pm2 = s.number("lift_coeff_ns2pm2", 0.0, 1e3);
    p.aero.balance_front_1 = s.number("balance_front_1", 0.0, 1.0);
    p.aero.rolling_resistance_n = s.number("rolling_resistance_n", 0.0, 1e5);
    s.finish();
  }
  {
    auto s = sim.section("tyre");
    p.tyre.longitudinal = readMagicFormula(s.section("longitudinal"));
    p.tyre.lateral = readMagicFormula(s.section("lateral"));
    p.tyre.nominal_load_n = s.number("nominal_load_n", 1.0, 1e6);
    p.tyre.load_sensitivity_1 = s.number("load_sensitivity_1", -1.0, 0.0);
    p.tyre.slip_speed_floor_mps = s.number("slip_speed_floor_mps", 0.05, 20.0);
    p.tyre.relaxation_length_long_m = s.number("relaxation_length_long_m", 1e-3, 5.0);
    p.tyre.relaxation_length_lat_m = s.number("relaxation_length_lat_m", 1e-3, 5.0);
    p.tyre.relaxation_blend_speed_mps = s.number("relaxation_blend_speed_mps", 0.01, 20.0);
    s.finish();
  }
  {
    auto s = sim.section("powertrain");
    p.powertrain.motor_torque_max_nm = s.number("motor_torque_max_nm", 0.0, 1e5);
    p.powertrain.motor_power_max_w = s.number("motor_power_max_w", 0.0, 1e7);
    p.powertrain.wheel_speed_max_radps = s.number("wheel_speed_max_radps", 1.0, 1e4);
    p.powertrain.torque_time_constant_s = s.number("torque_time_constant_s", 1e-4, 10.0);
    p.powertrain.battery_power_max_w = s.number("battery_power_max_w", 0.0, 4e7);
    p.powertrain.regen_fade_speed_radps = s.number("regen_fade_speed_radps", 0.01, 1e3);
    p.powertrain.charge_power_max_w = s.number("charge_power_max_w", 0.0, 4e7);
    p.powertrain.hydraulic_brakes = s.flag("hydraulic_brakes");
    s.finish();
  }
  {
    auto s = sim.section("brakes");
    p.brakes.pressure_max_pa = s.number("pressure_max_pa", 1.0, 1e9);
    p.brakes.torque_per_pressure_nm_per_pa = s.number("torque_per_pressure_nm_per_pa", 0.0, 1.0);
    p.brakes.bias_front_1 = s.number("bias_front_1", 0.0, 1.0);
    p.brakes.time_constant_s = s.number("time_constant_s", 1e-4, 10.0);
    s.finish();
  }
  {
    auto s = sim.section("steering");
    p.steering.rate_max_radps = s.number("rate_max_radps", 1e-3, 100.0);
    p.steering.angle_max_rad = s.number("angle_max_rad", 1e-3, 1.2);
    p.steering.natural_frequency_radps = s.number("natural_frequency_radps", 1.0, 500.0);
    p.steering.damping_ratio_1 = s.number("damping_ratio_1", 0.05, 10.0);
    p.steering.ackermann_1 = s.number("ackermann_1", 0.0, 1.0);
    s.finish();
  }
  {
    auto s = sim.section("sensors");
    p.sensors.noise_pos_m = s.number("noise_pos_m", 0.0, 10.0);
    p.sensors.noise_yaw_rad = s.number("noise_yaw_rad", 0.0, 1.0);
    p.sensors.noise_vel_mps = s.number("noise_vel_mps", 0.0, 10.0);
    p.sensors.noise_yaw_rate_radps = s.number("noise_yaw_rate_radps", 0.0, 10.0);
    p.sensors.noise_acc_mps2 = s.number("noise_acc_mps2", 0.0, 100.0);
    p.sensors.noise_delta_rad = s.number("noise_delta_rad", 0.0, 1.0);
    p.sensors.noise_ddelta_radps = s.number("noise_ddelta_radps", 0.0, 10.0);
    p.sensors.noise_omega_radps = s.number("noise_omega_radps", 0.0, 100.0);
    p.sensors.velocity_filter_time_s = s.number("velocity_filter_time_s", 0.0, 1.0);
    p.sensors.vx_bias_sigma_mps = s.number("vx_bias_sigma_mps", 0.0, 10.0);
    p.sensors.vy_bias_sigma_mps = s.number("vy_bias_sigma_mps", 0.0, 10.0);
    p.sensors.bias_correlation_time_s = s.number("bias_correlation_time_s", 1e-3, 1e4);
    p.sensors.yaw_rate_bias_radps = s.number("yaw_rate_bias_radps", -0.5, 0.5);
    p.sensors.vy_bias_mps = s.number("vy_bias_mps", -5.0, 5.0);
    p.sensors.ax_bias_mps2 = s.number("ax_bias_mps2", -20.0, 20.0);
    p.sensors.noise_enabled = s.flag("noise_enabled");
    s.finish();
  }
  {
    auto s = sim.section("delays");
    p.delays.sensors_s = s.number("sensors_s", 0.0, 1.0);
    p.delays.sensors_unstamped_s = s.number("sensors_unstamped_s", 0.0, 1.0);
    if (!(p.delays.sensors_unstamped_s <= p.delays.sensors_s))
      throw InputError(vehicle_yaml, s.lineOf("sensors_unstamped_s"),
                       "'sim.delays.sensors_unstamped_s' must not exceed sim.delays.sensors_s (it is the part of "
                       "the sensor latency the estimate's stamp does not show)");
    p.delays.steering_s = s.number("steering_s", 0.0, 1.0);
    p.delays.torque_bus_s = s.number("torque_bus_s", 0.0, 1.0);
    p.delays.mpc_computation_s = s.number("mpc_computation_s", 0.0, 1.0);
    s.finish();
  }
  {
    auto s = sim.section("integration");
    p.integration.substeps_1 = s.integer("substeps_1", 1, 100);
    s.finish();
  }
  sim.finish();
  return p;
}

}  // namespace codrive::sim
