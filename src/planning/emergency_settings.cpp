#include "planning/emergency_settings.hpp"

#include "core/error.hpp"
#include "core/yaml_strict.hpp"

namespace codrive::planning {

EmergencySettings loadEmergencySettings(const std::string& path, int reinit_after_failures) {
  return emergencySettingsFrom(core::loadYamlFile(path), path, reinit_after_failures);
}

EmergencySettings emergencySettingsFrom(const YAML::Node& doc, const std::string& path, int reinit_after_failures) {
  core::YamlSection root(doc, path, "");
  EmergencySettings s;
  auto e = root.section("emergency");
  // a missing key is reported at the section's header, as the other configuration files do
  for (const char* key :
       {"enabled", "failed_ticks_1", "plan_max_age_s", "predicted_excess_m", "predicted_stages_1",
        "estimate_max_age_s", "estimate_jump_m", "tracking_lag_s", "tracking_window_s", "tracking_n_m",
        "tracking_mu_rad", "tracking_leaving_n_m", "tracking_leaving_mu_rad", "continue_horizon_s",
        "tracking_leaving_excess_m", "decel_mps2", "grip_mps2", "lateral_accel_mps2", "stop_speed_mps",
        "horizon_s", "dt_s", "gain_n_radpm", "gain_mu_1"})
    if (!e.has(key)) throw InputError(path, root.lineOf("emergency"), std::string("missing key 'emergency.") + key + "'");
  s.enabled = e.flag("enabled");
  s.failed_ticks = e.integer("failed_ticks_1", 1, 1000);
  if (s.failed_ticks > reinit_after_failures) {
    throw InputError(path, e.lineOf("failed_ticks_1"),
                     "emergency.failed_ticks_1 must not exceed solver.reinit_after_failures_1 (" +
                         std::to_string(reinit_after_failures) + "): there the MPC's failure count restarts");
  }
  s.plan_max_age_s = e.number("plan_max_age_s", 0.001, 10.0);
  s.predicted_excess_m = e.number("predicted_excess_m", 0.0, 10.0);
  s.predicted_stages = e.integer("predicted_stages_1", 1, 400);
  s.estimate_max_age_s = e.number("estimate_max_age_s", 0.001, 10.0);
  s.estimate_jump_m = e.number("estimate_jump_m", 0.01, 100.0);
  s.tracking_lag_s = e.number("tracking_lag_s", 0.0, 1.5);
  s.tracking_window_s = e.number("tracking_window_s", 0.0, 1.0);
  s.tracking_n_m = e.number("tracking_n_m", 0.01, 100.0);
  s.tracking_mu_rad = e.number("tracking_mu_rad", 0.001, 3.2);
  s.tracking_leaving_n_m = e.number("tracking_leaving_n_m", 0.01, 100.0);
  s.tracking_leaving_mu_rad = e.number("tracking_leaving_mu_rad", 0.001, 3.2);
  if (s.tracking_leaving_n_m > s.tracking_n_m || s.tracking_leaving_mu_rad > s.tracking_mu_rad)
    throw InputError(path, e.lineOf("tracking_leaving_n_m"),
                     "emergency.tracking_leaving_n_m and tracking_leaving_mu_rad must not exceed tracking_n_m and "
                     "tracking_mu_rad: a car off its plan and leaving the track is caught before one only off it");
  s.continue_horizon_s = e.number("continue_horizon_s", 0.01, 10.0);
  s.tracking_leaving_excess_m = e.number("tracking_leaving_excess_m", 0.0, 10.0);
  s.decel_mps2 = e.number("decel_mps2", 0.5, 30.0);
  s.grip_mps2 = e.number("grip_mps2", 1.0, 50.0);
  s.lateral_accel_mps2 = e.number("lateral_accel_mps2", 0.5, 50.0);
  s.stop_speed_mps = e.number("stop_speed_mps", 0.05, 10.0);
  s.horizon_s = e.number("horizon_s", 0.1, 10.0);
  s.dt_s = e.number("dt_s", 0.001, 1.0);
  s.gain_n_radpm = e.number("gain_n_radpm", 0.0, 10.0);
  s.gain_mu_1 = e.number("gain_mu_1", 0.0, 10.0);
  e.finish();
  if (s.decel_mps2 > s.grip_mps2 || s.lateral_accel_mps2 > s.grip_mps2)
    throw InputError(path, e.line(), "emergency: decel_mps2 and lateral_accel_mps2 must not exceed grip_mps2");
  for (const char* other : {"horizon", "cost", "soft_constraints", "low_speed", "solver", "grip_observer"})
    if (root.has(other)) root.skip(other);
  root.finish();  // anything else at the top level is unknown
  return s;
}

}  // namespace codrive::planning
