#pragma once
// Settings of the safety layer: when it takes over from MPC-Curv, and how the emergency planner
// then stops the car on the track (config/mpc.yaml, section emergency:; every key required,
// with its unit; unknown, duplicate or missing keys and numbers out of range are InputErrors
// naming file and line).
#include <limits>
#include <string>

#include "core/settings_table.hpp"

namespace codrive::planning {

/// No values of its own: loadEmergencySettings sets every field from the file (NaN and 0 until then).
struct EmergencySettings {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  bool enabled = false;  ///< false: the MPC's plans pass unjudged (a comparison run only)
  // --- triggers: the solver
  /// consecutive MPC failures -> take over; at most MpcSettings::reinit_after_failures, where
  /// MPC-Curv starts over from the TRO line and its count of failures restarts
  int failed_ticks = 0;
  double plan_max_age_s = kUnset;      ///< no new plan for longer -> take over
  double predicted_excess_m = kUnset;  ///< plan's body beyond the real edge -> take over
  int predicted_stages = 0;            ///< stages of each plan judged (the near future)
  // --- triggers: the estimate
  double estimate_max_age_s = kUnset;  ///< estimate's stamp older than this on the safety's clock -> take over
  double estimate_jump_m = kUnset;     ///< estimate this far from its own motion since the last -> take over
  // --- triggers: the car against its plan
  double tracking_lag_s = kUnset;      ///< the car is judged against the plans made this long ago ...
  double tracking_window_s = kUnset;   ///< ... over this long: against the nearest of them
  double tracking_n_m = kUnset;        ///< |n| off those plans' poses at the estimate's time beyond this ...
  double tracking_mu_rad = kUnset;     ///< ... or |mu| off it beyond this: far off its plan, take over
  double tracking_leaving_n_m = kUnset;     ///< |n| or |mu| off it beyond these while the car's own
  double tracking_leaving_mu_rad = kUnset;  ///< motion leaves the track: take over if a stop runs less far
  double continue_horizon_s = kUnset;  ///< how far the car's own motion is extrapolated (speed, yaw rate)
  double tracking_leaving_excess_m = kUnset;  ///< ... and how far past the edge it must run the body
  // --- the stop
  double decel_mps2 = kUnset;          ///< braking on a straight (regenerative only)
  double grip_mps2 = kUnset;           ///< combined a_x, a_y budget (a friction circle)
  double lateral_accel_mps2 = kUnset;  ///< yaw-rate targets keep v r below this
  double stop_speed_mps = kUnset;      ///< the braking fades out below this speed: stop, never reverse
  double horizon_s = kUnset;
  double dt_s = kUnset;
  double gain_n_radpm = kUnset;        ///< steering per metre off the centre line
  double gain_mu_1 = kUnset;           ///< steering per radian of heading error
};

/// Reads the emergency: section of an MPC settings file (the file's other sections are left to
/// loadMpcSettings); reinit_after_failures is the MPC's, for the consistency check.
EmergencySettings loadEmergencySettings(const std::string& path, int reinit_after_failures);
/// The same from the file's parsed document (path names it in errors).
/// The keys of the emergency: section.
const core::SettingsTable<EmergencySettings>& emergencySettingsTable();
EmergencySettings emergencySettingsFrom(const YAML::Node& doc, const std::string& path, int reinit_after_failures);

}  // namespace codrive::planning
