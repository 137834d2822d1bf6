#include "report/summary_writer.hpp"

#include "report/map_json.hpp"
#include "report/output_file.hpp"

namespace codrive::report {

namespace {

nlohmann::json magicFormulaJson(const sim::MagicFormulaParams& m) {
  return {{"b_1", m.b_1}, {"c_1", m.c_1}, {"d_1", m.d_1}, {"e_1", m.e_1}};
}

}  // namespace

nlohmann::json carParamsJson(const sim::CarParams& p) {
  nlohmann::json j;
  j["chassis"] = {{"mass_kg", p.chassis.mass_kg},           {"yaw_inertia_kgm2", p.chassis.yaw_inertia_kgm2},
                  {"lf_m", p.chassis.lf_m},                 {"lr_m", p.chassis.lr_m},
                  {"track_front_m", p.chassis.track_front_m}, {"track_rear_m", p.chassis.track_rear_m},
                  {"cog_height_m", p.chassis.cog_height_m}};
  j["wheels"] = {{"radius_m", p.wheels.radius_m}, {"inertia_kgm2", p.wheels.inertia_kgm2}};
  const sim::SuspensionParams& q = p.suspension;
  j["suspension"] = {{"unsprung_mass_kg", q.unsprung_mass_kg},
                     {"roll_inertia_kgm2", q.roll_inertia_kgm2},
                     {"pitch_inertia_kgm2", q.pitch_inertia_kgm2},
                     {"roll_stiffness_front_nm_per_deg", q.roll_stiffness_front_nm_per_deg},
                     {"roll_stiffness_rear_nm_per_deg", q.roll_stiffness_rear_nm_per_deg},
                     {"roll_damping_ratio_1", q.roll_damping_ratio_1},
                     {"pitch_stiffness_nm_per_deg", q.pitch_stiffness_nm_per_deg},
                     {"pitch_damping_ratio_1", q.pitch_damping_ratio_1},
                     {"roll_centre_height_front_m", q.roll_centre_height_front_m},
                     {"roll_centre_height_rear_m", q.roll_centre_height_rear_m},
                     {"pitch_centre_height_m", q.pitch_centre_height_m}};
  j["aero"] = {{"drag_coeff_ns2pm2", p.aero.drag_coeff_ns2pm2},
               {"lift_coeff_ns2pm2", p.aero.lift_coeff_ns2pm2},
               {"balance_front_1", p.aero.balance_front_1},
               {"rolling_resistance_n", p.aero.rolling_resistance_n}};
  j["tyre"] = {{"longitudinal", magicFormulaJson(p.tyre.longitudinal)},
               {"lateral", magicFormulaJson(p.tyre.lateral)},
               {"nominal_load_n", p.tyre.nominal_load_n},
               {"load_sensitivity_1", p.tyre.load_sensitivity_1},
               {"slip_speed_floor_mps", p.tyre.slip_speed_floor_mps},
               {"relaxation_length_long_m", p.tyre.relaxation_length_long_m},
               {"relaxation_length_lat_m", p.tyre.relaxation_length_lat_m},
               {"relaxation_blend_speed_mps", p.tyre.relaxation_blend_speed_mps}};
  j["powertrain"] = {{"motor_torque_max_nm", p.powertrain.motor_torque_max_nm},
                     {"motor_power_max_w", p.powertrain.motor_power_max_w},
                     {"wheel_speed_max_radps", p.powertrain.wheel_speed_max_radps},
                     {"torque_time_constant_s", p.powertrain.torque_time_constant_s},
                     {"battery_power_max_w", p.powertrain.battery_power_max_w},
                     {"regen_fade_speed_radps", p.powertrain.regen_fade_speed_radps},
                     {"charge_power_max_w", p.powertrain.charge_power_max_w},
                     {"hydraulic_brakes", p.powertrain.hydraulic_brakes}};
  j["brakes"] = {{"pressure_max_pa", p.brakes.pressure_max_pa},
                 {"torque_per_pressure_nm_per_pa", p.brakes.torque_per_pressure_nm_per_pa},
                 {"bias_front_1", p.brakes.bias_front_1},
                 {"time_constant_s", p.brakes.time_constant_s}};
  j["steering"] = {{"rate_max_radps", p.steering.rate_max_radps},
                   {"angle_max_rad", p.steering.angle_max_rad},
                   {"natural_frequency_radps", p.steering.natural_frequency_radps},
                   {"damping_ratio_1", p.steering.damping_ratio_1},
                   {"ackermann_1", p.steering.ackermann_1}};
  const sim::SensorParams& s = p.sensors;
  j["sensors"] = {{"noise_pos_m", s.noise_pos_m},
                  {"noise_yaw_rad", s.noise_yaw_rad},
                  {"noise_vel_mps", s.noise_vel_mps},
                  {"noise_yaw_rate_radps", s.noise_yaw_rate_radps},
                  {"noise_acc_mps2", s.noise_acc_mps2},
                  {"noise_delta_rad", s.noise_delta_rad},
                  {"noise_ddelta_radps", s.noise_ddelta_radps},
                  {"noise_omega_radps", s.noise_omega_radps},
                  {"velocity_filter_time_s", s.velocity_filter_time_s},
                  {"vx_bias_sigma_mps", s.vx_bias_sigma_mps},
                  {"vy_bias_sigma_mps", s.vy_bias_sigma_mps},
                  {"bias_correlation_time_s", s.bias_correlation_time_s},
                  {"yaw_rate_bias_radps", s.yaw_rate_bias_radps},
                  {"vy_bias_mps", s.vy_bias_mps},
                  {"ax_bias_mps2", s.ax_bias_mps2},
                  {"noise_enabled", s.noise_enabled}};
  j["delays"] = {{"sensors_s", p.delays.sensors_s},
                 {"sensors_unstamped_s", p.delays.sensors_unstamped_s},
                 {"steering_s", p.delays.steering_s},
                 {"torque_bus_s", p.delays.torque_bus_s},
                 {"mpc_computation_s", p.delays.mpc_computation_s}};
  j["integration"] = {{"substeps_1", p.integration.substeps_1}};
  return j;
}

/// The run scored by the rules: penalties, counts (every lap, the unfinished too), scored laps,
/// and each contact and off-course with where it happened.
nlohmann::json scoringJson(const sim::RunSummary& s) {
  nlohmann::json contacts = nlohmann::json::array(), off = nlohmann::json::array();
  for (const sim::ConeContact& c : s.contacts)
    contacts.push_back({{"lap", c.lap}, {"t_s", c.t_s}, {"car_m", {c.x_m, c.y_m}},
                        {"cone_m", {c.cone.position.x(), c.cone.position.y()}},
                        {"class", track::coneClassName(c.cone.cls)}, {"line", c.cone.line}});
  for (const sim::OffCourse& o : s.off_courses) off.push_back({{"lap", o.lap}, {"t_s", o.t_s}, {"car_m", {o.x_m, o.y_m}}});
  return {{"rules", s.scoring.rules},
          {"cone_down_or_out_s", s.scoring.cone_down_or_out_s},
          {"off_course_s", s.scoring.off_course_s},
          {"cones_scored", s.cones_scored},
          {"cones_hit", s.contacts.size()},
          {"off_courses", s.off_courses.size()},
          {"best_scored_lap_s", s.best_scored_lap_s},
          {"mean_scored_lap_s", s.mean_scored_lap_s},
          {"contacts", contacts},
          {"off_course_events", off}};
}

nlohmann::json summaryJson(const sim::RunSummary& s, const nlohmann::json& settings) {
  nlohmann::json j;
  j["stack"] = s.stack;
  j["track"] = s.track;
  if (s.map) j["map"] = mapReportJson(*s.map);
  // plant: the kind and, for the four-wheel car, the parameters in effect
  nlohmann::json plant = s.plant == sim::PlantKind::kCar ? carParamsJson(s.plant_params) : nlohmann::json::object();
  plant["kind"] = sim::toString(s.plant);
  j["plant"] = plant;
  j["delays_s"] = {{"steering", s.delays.steering_s},
                   {"torque_bus", s.delays.torque_bus_s},
                   {"sensors", s.delays.sensors_s},
                   {"sensors_unstamped", s.delays.sensors_unstamped_s},
                   {"mpc_computation", s.delays.mpc_computation_s}};
  j["mpc_delay_mode"] = s.delays.mpc_mode;  // fixed, measured (mpc_computation: median) or none
  j["laps"] = nlohmann::json::array();
  for (const sim::LapRecord& l : s.laps)
    j["laps"].push_back({{"lap", l.lap}, {"time_s", l.time_s}, {"left_track", l.left_track},
                         {"max_abs_n_excess_m", l.max_abs_n_excess_m}, {"cones_hit", l.cones_hit},
                         {"off_courses", l.off_courses}, {"scored_time_s", l.scored_time_s}});
  j["best_lap_s"] = s.best_lap_s;
  j["mean_lap_s"] = s.mean_lap_s;
  j["left_track"] = s.left_track;
  j["scoring"] = scoringJson(s);
  j["completed"] = s.completed;
  j["failure"] = s.failure;
  j["tro_lap_time_s"] = s.tro_lap_time_s;
  j["mpc"] = {{"solves", s.mpc.count}, {"median_ms", s.mpc.median_ms}, {"p99_ms", s.mpc.p99_ms},
              {"max_ms", s.mpc.max_ms}, {"mean_ms", s.mpc.mean_ms}, {"failures", s.mpc_failures}};
  // Steps per SQP outcome (every outcome listed, zeros included): converged, iteration_limit
  // and deadline steps succeeded; qp_iteration_limit, qp_deadline, infeasible, qp_failure and
  // non_finite ones fell back to the previous plan.
  nlohmann::json outcomes = nlohmann::json::object();
  for (int i = 0; i < solver::kSqpStatusCount; ++i)
    outcomes[solver::toString(static_cast<solver::SqpStatus>(i))] = s.mpc_outcomes[static_cast<std::size_t>(i)];
  j["mpc"]["outcomes"] = outcomes;
  j["mpc"]["qp_iterations_mean"] = s.mpc_qp_iterations_mean;
  j["mpc"]["qp_iterations_max"] = s.mpc_qp_iterations_max;
  j["llc"] = {{"ticks", s.llc.count}, {"median_ms", s.llc.median_ms}, {"max_ms", s.llc.max_ms}};
  j["emergency"] = {{"activations", s.emergency_activations}, {"time_s", s.emergency_time_s},
                    {"cause", s.emergency_cause}};
  j["yaw_rate_rms_error_radps"] = s.yaw_rate_rms_error_radps;
  j["yaw_rate_rms_relative_1"] = s.yaw_rate_rms_relative_1;
  j["max_slip_ratio_1"] = s.max_slip_ratio_1;
  j["slip_band_fraction_1"] = s.slip_band_fraction_1;
  j["max_abs_n_excess_m"] = s.max_abs_n_excess_m;
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = s.wall_time_s;
  j["realtime_factor"] = s.realtime_factor;
  j["max_ay_mps2"] = s.max_ay_mps2;
  j["max_ax_mps2"] = s.max_ax_mps2;
  j["min_ax_mps2"] = s.min_ax_mps2;
  if (s.plant == sim::PlantKind::kCar)
    j["braking"] = {{"regen_energy_j", s.braking.regen_j},
                    {"friction_brake_energy_j", s.braking.friction_j},
                    {"regen_share_1", s.braking.regenShare_1()},
                    {"peak_charge_power_w", s.braking.peak_charge_power_w}};
  j["settings"] = settings;
  return j;
}

void writeSummaryJson(const sim::RunSummary& run, const std::string& path, const nlohmann::json& settings) {
  openOutput(path) << summaryJson(run, settings).dump(2) << '\n';
}

void writeMpcStepsCsv(const sim::RunSummary& run, const std::string& path) {
  std::ofstream out = openOutput(path);
  out.precision(9);
  out << "t_s,solve_ms,ok\n";
  for (const sim::MpcStepRecord& m : run.mpc_steps) out << m.t_s << ',' << 1e3 * m.solve_s << ',' << (m.ok ? 1 : 0) << '\n';
}

}  // namespace codrive::report
