// Loader of the simulator's `sim:` section. Every key is required and range-checked; the ranges
// reject absurd magnitudes as well as signs that make no physical sense.
#include <sstream>
#include <utility>

#include "core/error.hpp"
#include "core/yaml_strict.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::sim {
namespace {

/// The car itself: chassis, wheels, suspension and aero.
core::SettingsTable<CarParams> carBodyRows() {
  using S = CarParams;
  return {
      {"sim.chassis.mass_kg", "kg", 1.0, 1e5, [](S& s) -> auto& { return s.chassis.mass_kg; }},
      {"sim.chassis.yaw_inertia_kgm2", "kg m^2", 0.01, 1e6, [](S& s) -> auto& { return s.chassis.yaw_inertia_kgm2; }},
      {"sim.chassis.lf_m", "m", 0.01, 20.0, [](S& s) -> auto& { return s.chassis.lf_m; }},
      {"sim.chassis.lr_m", "m", 0.01, 20.0, [](S& s) -> auto& { return s.chassis.lr_m; }},
      {"sim.chassis.track_front_m", "m", 0.05, 10.0, [](S& s) -> auto& { return s.chassis.track_front_m; }},
      {"sim.chassis.track_rear_m", "m", 0.05, 10.0, [](S& s) -> auto& { return s.chassis.track_rear_m; }},
      {"sim.chassis.cog_height_m", "m", 0.0, 10.0, [](S& s) -> auto& { return s.chassis.cog_height_m; }},
      {"sim.wheels.radius_m", "m", 0.01, 5.0, [](S& s) -> auto& { return s.wheels.radius_m; }},
      {"sim.wheels.inertia_kgm2", "kg m^2", 1e-4, 1e3, [](S& s) -> auto& { return s.wheels.inertia_kgm2; }},
      {"sim.suspension.unsprung_mass_kg", "kg", 0.0, 1e5, [](S& s) -> auto& { return s.suspension.unsprung_mass_kg; }},
      {"sim.suspension.roll_inertia_kgm2", "kg m^2", 0.01, 1e6,
       [](S& s) -> auto& { return s.suspension.roll_inertia_kgm2; }},
      {"sim.suspension.pitch_inertia_kgm2", "kg m^2", 0.01, 1e6,
       [](S& s) -> auto& { return s.suspension.pitch_inertia_kgm2; }},
      {"sim.suspension.roll_stiffness_front_nm_per_deg", "N m/deg", 0.0, 1e6,
       [](S& s) -> auto& { return s.suspension.roll_stiffness_front_nm_per_deg; }},
      {"sim.suspension.roll_stiffness_rear_nm_per_deg", "N m/deg", 0.0, 1e6,
       [](S& s) -> auto& { return s.suspension.roll_stiffness_rear_nm_per_deg; }},
      {"sim.suspension.roll_damping_ratio_1", "1", 0.0, 10.0,
       [](S& s) -> auto& { return s.suspension.roll_damping_ratio_1; }},
      {"sim.suspension.pitch_stiffness_nm_per_deg", "N m/deg", 1.0, 1e7,
       [](S& s) -> auto& { return s.suspension.pitch_stiffness_nm_per_deg; }},
      {"sim.suspension.pitch_damping_ratio_1", "1", 0.0, 10.0,
       [](S& s) -> auto& { return s.suspension.pitch_damping_ratio_1; }},
      // at most sim.chassis.cog_height_m: a bound no row can hold (checkCarParams); 10 m is the CoG's own
      {"sim.suspension.roll_centre_height_front_m", "m", 0.0, 10.0,
       [](S& s) -> auto& { return s.suspension.roll_centre_height_front_m; }},
      {"sim.suspension.roll_centre_height_rear_m", "m", 0.0, 10.0,
       [](S& s) -> auto& { return s.suspension.roll_centre_height_rear_m; }},
      {"sim.suspension.pitch_centre_height_m", "m", 0.0, 10.0,
       [](S& s) -> auto& { return s.suspension.pitch_centre_height_m; }},
      {"sim.aero.drag_coeff_ns2pm2", "N s^2/m^2", 0.0, 1e3, [](S& s) -> auto& { return s.aero.drag_coeff_ns2pm2; }},
      {"sim.aero.lift_coeff_ns2pm2", "N s^2/m^2", 0.0, 1e3, [](S& s) -> auto& { return s.aero.lift_coeff_ns2pm2; }},
      {"sim.aero.balance_front_1", "1", 0.0, 1.0, [](S& s) -> auto& { return s.aero.balance_front_1; }},
      {"sim.aero.rolling_resistance_n", "N", 0.0, 1e5, [](S& s) -> auto& { return s.aero.rolling_resistance_n; }},
  };
}

/// What makes and limits the forces: tyre, powertrain, brakes and steering.
core::SettingsTable<CarParams> carTyreAndActuatorRows() {
  using S = CarParams;
  return {
      // one Magic Formula per direction, the same ranges both ways; C in (1, 2): the curve has a
      // peak and stays positive beyond it
      {"sim.tyre.longitudinal.b_1", "1", 0.1, 100.0, [](S& s) -> auto& { return s.tyre.longitudinal.b_1; }},
      {"sim.tyre.longitudinal.c_1", "1", 1.0001, 1.9999, [](S& s) -> auto& { return s.tyre.longitudinal.c_1; }},
      {"sim.tyre.longitudinal.d_1", "1", 0.1, 5.0, [](S& s) -> auto& { return s.tyre.longitudinal.d_1; }},
      {"sim.tyre.longitudinal.e_1", "1", -10.0, 0.99, [](S& s) -> auto& { return s.tyre.longitudinal.e_1; }},
      {"sim.tyre.lateral.b_1", "1", 0.1, 100.0, [](S& s) -> auto& { return s.tyre.lateral.b_1; }},
      {"sim.tyre.lateral.c_1", "1", 1.0001, 1.9999, [](S& s) -> auto& { return s.tyre.lateral.c_1; }},
      {"sim.tyre.lateral.d_1", "1", 0.1, 5.0, [](S& s) -> auto& { return s.tyre.lateral.d_1; }},
      {"sim.tyre.lateral.e_1", "1", -10.0, 0.99, [](S& s) -> auto& { return s.tyre.lateral.e_1; }},
      {"sim.tyre.nominal_load_n", "N", 1.0, 1e6, [](S& s) -> auto& { return s.tyre.nominal_load_n; }},
      {"sim.tyre.load_sensitivity_1", "1", -1.0, 0.0, [](S& s) -> auto& { return s.tyre.load_sensitivity_1; }},
      {"sim.tyre.slip_speed_floor_mps", "m/s", 0.05, 20.0, [](S& s) -> auto& { return s.tyre.slip_speed_floor_mps; }},
      {"sim.tyre.relaxation_length_long_m", "m", 1e-3, 5.0,
       [](S& s) -> auto& { return s.tyre.relaxation_length_long_m; }},
      {"sim.tyre.relaxation_length_lat_m", "m", 1e-3, 5.0,
       [](S& s) -> auto& { return s.tyre.relaxation_length_lat_m; }},
      {"sim.tyre.relaxation_blend_speed_mps", "m/s", 0.01, 20.0,
       [](S& s) -> auto& { return s.tyre.relaxation_blend_speed_mps; }},
      {"sim.powertrain.motor_torque_max_nm", "N m", 0.0, 1e5,
       [](S& s) -> auto& { return s.powertrain.motor_torque_max_nm; }},
      {"sim.powertrain.motor_power_max_w", "W", 0.0, 1e7, [](S& s) -> auto& { return s.powertrain.motor_power_max_w; }},
      {"sim.powertrain.wheel_speed_max_radps", "rad/s", 1.0, 1e4,
       [](S& s) -> auto& { return s.powertrain.wheel_speed_max_radps; }},
      {"sim.powertrain.torque_time_constant_s", "s", 1e-4, 10.0,
       [](S& s) -> auto& { return s.powertrain.torque_time_constant_s; }},
      {"sim.powertrain.battery_power_max_w", "W", 0.0, 4e7,
       [](S& s) -> auto& { return s.powertrain.battery_power_max_w; }},
      {"sim.powertrain.regen_fade_speed_radps", "rad/s", 0.01, 1e3,
       [](S& s) -> auto& { return s.powertrain.regen_fade_speed_radps; }},
      {"sim.powertrain.charge_power_max_w", "W", 0.0, 4e7,
       [](S& s) -> auto& { return s.powertrain.charge_power_max_w; }},
      {"sim.powertrain.hydraulic_brakes", [](S& s) -> auto& { return s.powertrain.hydraulic_brakes; }},
      {"sim.brakes.pressure_max_pa", "Pa", 1.0, 1e9, [](S& s) -> auto& { return s.brakes.pressure_max_pa; }},
      {"sim.brakes.torque_per_pressure_nm_per_pa", "N m/Pa", 0.0, 1.0,
       [](S& s) -> auto& { return s.brakes.torque_per_pressure_nm_per_pa; }},
      {"sim.brakes.bias_front_1", "1", 0.0, 1.0, [](S& s) -> auto& { return s.brakes.bias_front_1; }},
      {"sim.brakes.time_constant_s", "s", 1e-4, 10.0, [](S& s) -> auto& { return s.brakes.time_constant_s; }},
      {"sim.steering.rate_max_radps", "rad/s", 1e-3, 100.0, [](S& s) -> auto& { return s.steering.rate_max_radps; }},
      {"sim.steering.angle_max_rad", "rad", 1e-3, 1.2, [](S& s) -> auto& { return s.steering.angle_max_rad; }},
      {"sim.steering.natural_frequency_radps", "rad/s", 1.0, 500.0,
       [](S& s) -> auto& { return s.steering.natural_frequency_radps; }},
      {"sim.steering.damping_ratio_1", "1", 0.05, 10.0, [](S& s) -> auto& { return s.steering.damping_ratio_1; }},
      {"sim.steering.ackermann_1", "1", 0.0, 1.0, [](S& s) -> auto& { return s.steering.ackermann_1; }},
  };
}

/// The estimate and the loop: sensors, delays and integration.
core::SettingsTable<CarParams> carLoopRows() {
  using S = CarParams;
  return {
      {"sim.sensors.noise_pos_m", "m", 0.0, 10.0, [](S& s) -> auto& { return s.sensors.noise_pos_m; }},
      {"sim.sensors.noise_yaw_rad", "rad", 0.0, 1.0, [](S& s) -> auto& { return s.sensors.noise_yaw_rad; }},
      {"sim.sensors.noise_vel_mps", "m/s", 0.0, 10.0, [](S& s) -> auto& { return s.sensors.noise_vel_mps; }},
      {"sim.sensors.noise_yaw_rate_radps", "rad/s", 0.0, 10.0,
       [](S& s) -> auto& { return s.sensors.noise_yaw_rate_radps; }},
      {"sim.sensors.noise_acc_mps2", "m/s^2", 0.0, 100.0, [](S& s) -> auto& { return s.sensors.noise_acc_mps2; }},
      {"sim.sensors.noise_delta_rad", "rad", 0.0, 1.0, [](S& s) -> auto& { return s.sensors.noise_delta_rad; }},
      {"sim.sensors.noise_ddelta_radps", "rad/s", 0.0, 10.0,
       [](S& s) -> auto& { return s.sensors.noise_ddelta_radps; }},
      {"sim.sensors.noise_omega_radps", "rad/s", 0.0, 100.0, [](S& s) -> auto& { return s.sensors.noise_omega_radps; }},
      {"sim.sensors.velocity_filter_time_s", "s", 0.0, 1.0,
       [](S& s) -> auto& { return s.sensors.velocity_filter_time_s; }},
      {"sim.sensors.vx_bias_sigma_mps", "m/s", 0.0, 10.0, [](S& s) -> auto& { return s.sensors.vx_bias_sigma_mps; }},
      {"sim.sensors.vy_bias_sigma_mps", "m/s", 0.0, 10.0, [](S& s) -> auto& { return s.sensors.vy_bias_sigma_mps; }},
      {"sim.sensors.bias_correlation_time_s", "s", 1e-3, 1e4,
       [](S& s) -> auto& { return s.sensors.bias_correlation_time_s; }},
      {"sim.sensors.yaw_rate_bias_radps", "rad/s", -0.5, 0.5,
       [](S& s) -> auto& { return s.sensors.yaw_rate_bias_radps; }},
      {"sim.sensors.vy_bias_mps", "m/s", -5.0, 5.0, [](S& s) -> auto& { return s.sensors.vy_bias_mps; }},
      {"sim.sensors.ax_bias_mps2", "m/s^2", -20.0, 20.0, [](S& s) -> auto& { return s.sensors.ax_bias_mps2; }},
      {"sim.sensors.noise_enabled", [](S& s) -> auto& { return s.sensors.noise_enabled; }},
      {"sim.delays.sensors_s", "s", 0.0, 1.0, [](S& s) -> auto& { return s.delays.sensors_s; }},
      {"sim.delays.sensors_unstamped_s", "s", 0.0, 1.0, [](S& s) -> auto& { return s.delays.sensors_unstamped_s; }},
      {"sim.delays.steering_s", "s", 0.0, 1.0, [](S& s) -> auto& { return s.delays.steering_s; }},
      {"sim.delays.torque_bus_s", "s", 0.0, 1.0, [](S& s) -> auto& { return s.delays.torque_bus_s; }},
      {"sim.delays.mpc_computation_s", "s", 0.0, 1.0, [](S& s) -> auto& { return s.delays.mpc_computation_s; }},
      {"sim.integration.substeps_1", "1", 1, 100, [](S& s) -> auto& { return s.integration.substeps_1; }},
  };
}

/// The checks between keys, made after the table has read them all; each error names the line
/// of the key it is about.
void checkCarParams(const CarParams& p, core::YamlSection root) {
  core::YamlSection sim = root.section("sim");
  const core::YamlSection s = sim.section("suspension");
  const SuspensionParams& q = p.suspension;
  if (!(q.unsprung_mass_kg < 0.8 * p.chassis.mass_kg))
    throw InputError(root.file(), s.lineOf("unsprung_mass_kg"),
                     "'sim.suspension.unsprung_mass_kg' must be below 80 % of sim.chassis.mass_kg");
  if (!(q.roll_stiffness_front_nm_per_deg + q.roll_stiffness_rear_nm_per_deg >= 1.0))
    throw InputError(root.file(), s.lineOf("roll_stiffness_rear_nm_per_deg"),
                     "'sim.suspension' roll stiffness of both axles together must be at least 1 N m/deg");
  // Roll and pitch centres between the ground and the CoG: a range that depends on another key
  // (sim.chassis.cog_height_m), so it cannot be a table row; the rows hold [0, 10].
  const double h = p.chassis.cog_height_m;
  const std::pair<const char*, double> centres[] = {{"roll_centre_height_front_m", q.roll_centre_height_front_m},
                                                    {"roll_centre_height_rear_m", q.roll_centre_height_rear_m},
                                                    {"pitch_centre_height_m", q.pitch_centre_height_m}};
  for (const auto& [key, value] : centres)
    if (value > h) {
      std::ostringstream os;
      os << "'sim.suspension." << key << "' = " << value << " is outside the physical range [0, " << h
         << "] (the ground to sim.chassis.cog_height_m)";
      throw InputError(root.file(), s.lineOf(key), os.str());
    }
  if (!(p.delays.sensors_unstamped_s <= p.delays.sensors_s))
    throw InputError(root.file(), sim.section("delays").lineOf("sensors_unstamped_s"),
                     "'sim.delays.sensors_unstamped_s' must not exceed sim.delays.sensors_s (it is the part of "
                     "the sensor latency the estimate's stamp does not show)");
}

}  // namespace

const core::SettingsTable<CarParams>& carParamsTable() {
  static const core::SettingsTable<CarParams> table = [] {
    core::SettingsTable<CarParams> rows = carBodyRows();
    for (const auto& part : {carTyreAndActuatorRows(), carLoopRows()})
      rows.insert(rows.end(), part.begin(), part.end());
    return rows;
  }();
  return table;
}

CarParams loadCarParams(const std::string& vehicle_yaml) {
  return carParamsFrom(core::loadYamlFile(vehicle_yaml), vehicle_yaml);
}

CarParams carParamsFrom(const YAML::Node& doc, const std::string& vehicle_yaml) {
  core::YamlSection root(doc, vehicle_yaml, "");
  CarParams p;
  core::loadSettings(carParamsTable(), root, p);  // the sim: section, finished
  checkCarParams(p, root);
  // The top level is not finished: its other sections are the planning model's (vehicleParamsTable).
  return p;
}

}  // namespace codrive::sim
