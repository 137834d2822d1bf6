#pragma once
// The safety layer's planner: when it takes MPC-Curv's place (sim::SafetyComponent says when),
// a stop along the centre line replaces its trajectory, in the same TargetTrajectory
// shape the LLC follows. Steering onto the centre line (curvature feed-forward, feedback on n
// and mu); the yaw rate kept within a lateral acceleration, the braking firm on a straight and
// harder where a corner within the stopping distance needs it (its speed at that lateral
// acceleration), always within what the friction circle leaves beside the lateral acceleration,
// fading out near standstill so the car stops without reversing.
#include "core/signals.hpp"
#include "model/vehicle_params.hpp"
#include "planning/emergency_settings.hpp"
#include <vector>

#include "track/frenet_pose.hpp"
#include "track/reference_path.hpp"

namespace codrive::planning {

class EmergencyPlanner {
 public:
  EmergencyPlanner(const model::VehicleParams& vehicle, const EmergencySettings& settings = {});
  /// A stop from the estimated curvilinear pose (s, n, mu) at speed vx, starting at t_s. The
  /// poses ahead are predicted with the kinematic model of the targets themselves; `poses`, when
  /// given, receives them (one per target sample). grip_share_1 scales the stop's friction
  /// circle and lateral acceleration, braking_share_1 its braking (the grip the car has shown,
  /// GripObserver: a stop on a wet track must not ask for dry grip).
  TargetTrajectory plan(double t_s, const track::ReferencePath& track, double s_m, double n_m, double mu_rad,
                        double vx_mps, std::vector<track::FrenetPose>* poses = nullptr, double grip_share_1 = 1.0,
                        double braking_share_1 = 1.0) const;
  const EmergencySettings& settings() const { return settings_; }

 private:
  model::VehicleParams vehicle_;
  EmergencySettings settings_;
};

}  // namespace codrive::planning
