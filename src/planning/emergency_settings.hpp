#pragma once
// Settings of the safety layer: when it takes over from MPC-Curv, and how the emergency planner
// then stops the car on the track (config/mpc.yaml, section emergency:; every key required,
// with its unit; unknown, duplicate or missing keys and numbers out of range are InputErrors
// naming file and line).
#include <string>

namespace codrive::planning {

struct EmergencySettings {
  // --- triggers
  /// consecutive MPC failures -> take over; at most MpcSettings::reinit_after_failures, where
  /// MPC-Curv starts over from the TRO line and its count of failures restarts
  int failed_ticks = 3;
  double predicted_excess_m = 0.3;  ///< plan's body beyond the real edge -> take over
  int predicted_stages = 12;        ///< stages of each plan judged (the near future)
  // --- the stop
  double decel_mps2 = 8.0;          ///< braking on a straight (regenerative only)
  double grip_mps2 = 12.0;          ///< combined a_x, a_y budget (a friction circle)
  double lateral_accel_mps2 = 10.0; ///< yaw-rate targets keep v r below this
  double stop_speed_mps = 1.0;      ///< the braking fades out below this speed: stop, never reverse
  double horizon_s = 1.5;
  double dt_s = 0.025;
  double gain_n_radpm = 0.15;       ///< steering per metre off the centre line
  double gain_mu_1 = 0.8;           ///< steering per radian of heading error
};

/// Reads the emergency: section of an MPC settings file (the file's other sections are left to
/// loadMpcSettings); reinit_after_failures is the MPC's, for the consistency check.
EmergencySettings loadEmergencySettings(const std::string& path, int reinit_after_failures);

}  // namespace codrive::planning
