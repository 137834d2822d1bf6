#include "report/summary_writer.hpp"

#include "report/map_json.hpp"
#include "report/output_file.hpp"

namespace codrive::report {

nlohmann::json carParamsJson(const sim::CarParams& p) {
  // the vehicle file's sim: section as in effect, and whether the run had sensor noise (--noise)
  nlohmann::json j = core::settingsJson(sim::carParamsTable(), p).at("sim");
  j["sensors"]["noise_enabled"] = p.sensors.noise_enabled;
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

nlohmann::json wallClockJson(const sim::RealtimeRun& r) {
  const auto quantiles = [](double p50, double p99, double max) {
    return nlohmann::json{{"p50", p50}, {"p99", p99}, {"max", max}};
  };
  nlohmann::json components = nlohmann::json::array(), links = nlohmann::json::array();
  for (const sim::RealtimeComponent& c : r.components)
    components.push_back({{"name", c.name},
                          {"period_s", c.period_s},
                          {"ticks", c.ticks},
                          {"deadline_misses", c.misses},
                          {"lateness_s", quantiles(c.lateness_p50_s, c.lateness_p99_s, c.lateness_max_s)},
                          {"compute_s", quantiles(c.compute_p50_s, c.compute_p99_s, c.compute_max_s)}});
  for (const sim::LinkLatency& l : r.links)
    links.push_back(
        {{"name", l.name}, {"messages", l.count}, {"p50_s", l.p50_s}, {"p99_s", l.p99_s}, {"max_s", l.max_s}});
  return {{"process", r.process},
          {"threads", {{"fifo_priority", r.fifo_priority}, {"cpus", r.cpus}}},
          {"components", components},
          {"links", links},
          {"notes", r.notes},
          {"events", r.events}};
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
  j["final_speed_mps"] = s.final_speed_mps;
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
  if (s.wall_clock) {
    j["wall_clock"] = wallClockJson(*s.wall_clock);
    // a process of the car alone: the stack's figures are the car's computer's (its summary.json)
    if (s.wall_clock->process == "plant serve")
      for (const char* key : {"mpc", "llc", "emergency", "yaw_rate_rms_error_radps", "yaw_rate_rms_relative_1",
                              "tro_lap_time_s", "mpc_delay_mode"})
        j.erase(key);
  }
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
