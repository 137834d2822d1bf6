#pragma once
// The safety layer's planner: when MPC-Curv fails or predicts leaving the track, a controlled
// slow-down along the centre line replaces its trajectory (constant regenerative deceleration,
// steering onto the centre line), in the same TargetTrajectory shape the LLC follows.
#include "core/signals.hpp"
#include "model/vehicle_params.hpp"
#include "track/reference_path.hpp"

namespace codrive::planning {

struct EmergencySettings {
  double decel_mps2 = 9.0;          ///< regenerative braking, well inside the grip
  /// yaw-rate targets keep v r below this; with the braking about 0.9 of the low-speed grip, so
  /// the slow-down can still follow a hairpin instead of running straight on
  double lateral_accel_mps2 = 11.0;
  double min_speed_mps = 3.0;       ///< slows to this, then holds it (keeps steering authority)
  double horizon_s = 1.5;
  double dt_s = 0.025;
  double gain_n_radpm = 0.15;       ///< steering per metre off the centre line
  double gain_mu_1 = 0.8;           ///< steering per radian of heading error
  double predicted_excess_m = 1e9;  ///< MPC plan this far outside the track -> take over
  /// consecutive MPC failures -> take over; before that the shifted previous plan (1.5 s long)
  /// is followed, which after a single timed-out tick is far closer to the line than a slow-down
  int failed_ticks = 4;
  double hold_s = 0.5;              ///< minimum duration of a take-over
};

class EmergencyPlanner {
 public:
  EmergencyPlanner(const model::VehicleParams& vehicle, const EmergencySettings& settings = {});
  /// A slow-down from the estimated curvilinear pose (s, n, mu) at speed vx, starting at t_s.
  TargetTrajectory plan(double t_s, const track::ReferencePath& track, double s_m, double n_m, double mu_rad,
                        double vx_mps) const;
  const EmergencySettings& settings() const { return settings_; }

 private:
  model::VehicleParams vehicle_;
  EmergencySettings settings_;
};

}  // namespace codrive::planning
