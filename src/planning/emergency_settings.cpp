#include "planning/emergency_settings.hpp"

#include "core/error.hpp"
#include "core/yaml_strict.hpp"
#include "planning/grip_observer.hpp"
#include "planning/mpc_settings.hpp"

namespace codrive::planning {

EmergencySettings loadEmergencySettings(const std::string& path, int reinit_after_failures) {
  return emergencySettingsFrom(core::loadYamlFile(path), path, reinit_after_failures);
}

const core::SettingsTable<EmergencySettings>& emergencySettingsTable() {
  using S = EmergencySettings;
  static const core::SettingsTable<S> table = {
      {"emergency.enabled", [](S& s) -> auto& { return s.enabled; }},
      {"emergency.failed_ticks_1", "1", 1, 1000, [](S& s) -> auto& { return s.failed_ticks; }},
      {"emergency.plan_max_age_s", "s", 0.001, 10.0, [](S& s) -> auto& { return s.plan_max_age_s; }},
      {"emergency.predicted_excess_m", "m", 0.0, 10.0, [](S& s) -> auto& { return s.predicted_excess_m; }},
      {"emergency.predicted_stages_1", "1", 1, 400, [](S& s) -> auto& { return s.predicted_stages; }},
      {"emergency.estimate_max_age_s", "s", 0.001, 10.0, [](S& s) -> auto& { return s.estimate_max_age_s; }},
      {"emergency.estimate_jump_m", "m", 0.01, 100.0, [](S& s) -> auto& { return s.estimate_jump_m; }},
      {"emergency.tracking_lag_s", "s", 0.0, 1.5, [](S& s) -> auto& { return s.tracking_lag_s; }},
      {"emergency.tracking_window_s", "s", 0.0, 1.0, [](S& s) -> auto& { return s.tracking_window_s; }},
      {"emergency.tracking_n_m", "m", 0.01, 100.0, [](S& s) -> auto& { return s.tracking_n_m; }},
      {"emergency.tracking_mu_rad", "rad", 0.001, 3.2, [](S& s) -> auto& { return s.tracking_mu_rad; }},
      {"emergency.tracking_leaving_n_m", "m", 0.01, 100.0, [](S& s) -> auto& { return s.tracking_leaving_n_m; }},
      {"emergency.tracking_leaving_mu_rad", "rad", 0.001, 3.2, [](S& s) -> auto& { return s.tracking_leaving_mu_rad; }},
      {"emergency.continue_horizon_s", "s", 0.01, 10.0, [](S& s) -> auto& { return s.continue_horizon_s; }},
      {"emergency.tracking_leaving_excess_m", "m", 0.0, 10.0,
       [](S& s) -> auto& { return s.tracking_leaving_excess_m; }},
      {"emergency.decel_mps2", "m/s^2", 0.5, 30.0, [](S& s) -> auto& { return s.decel_mps2; }},
      {"emergency.grip_mps2", "m/s^2", 1.0, 50.0, [](S& s) -> auto& { return s.grip_mps2; }},
      {"emergency.lateral_accel_mps2", "m/s^2", 0.5, 50.0, [](S& s) -> auto& { return s.lateral_accel_mps2; }},
      {"emergency.stop_speed_mps", "m/s", 0.05, 10.0, [](S& s) -> auto& { return s.stop_speed_mps; }},
      {"emergency.horizon_s", "s", 0.1, 10.0, [](S& s) -> auto& { return s.horizon_s; }},
      {"emergency.dt_s", "s", 0.001, 1.0, [](S& s) -> auto& { return s.dt_s; }},
      {"emergency.gain_n_radpm", "rad/m", 0.0, 10.0, [](S& s) -> auto& { return s.gain_n_radpm; }},
      {"emergency.gain_mu_1", "1", 0.0, 10.0, [](S& s) -> auto& { return s.gain_mu_1; }},
  };
  return table;
}

EmergencySettings emergencySettingsFrom(const YAML::Node& doc, const std::string& path, int reinit_after_failures) {
  core::YamlSection root(doc, path, "");
  EmergencySettings s;
  core::loadSettings(emergencySettingsTable(), root, s);
  const core::YamlSection e = root.section("emergency");
  if (s.failed_ticks > reinit_after_failures) {
    throw InputError(path, e.lineOf("failed_ticks_1"),
                     "emergency.failed_ticks_1 must not exceed solver.reinit_after_failures_1 (" +
                         std::to_string(reinit_after_failures) + "): there the MPC's failure count restarts");
  }
  if (s.tracking_leaving_n_m > s.tracking_n_m || s.tracking_leaving_mu_rad > s.tracking_mu_rad)
    throw InputError(path, e.lineOf("tracking_leaving_n_m"),
                     "emergency.tracking_leaving_n_m and tracking_leaving_mu_rad must not exceed tracking_n_m and "
                     "tracking_mu_rad: a car off its plan and leaving the track is caught before one only off it");
  if (s.decel_mps2 > s.grip_mps2 || s.lateral_accel_mps2 > s.grip_mps2)
    throw InputError(path, e.line(), "emergency: decel_mps2 and lateral_accel_mps2 must not exceed grip_mps2");
  core::skipSectionsOf(mpcSettingsTable(), root);           // MPC-Curv's
  core::skipSectionsOf(gripObserverSettingsTable(), root);  // the grip observers'
  root.finish();  // anything else at the top level is unknown
  return s;
}

}  // namespace codrive::planning
