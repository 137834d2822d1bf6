#pragma once
// The safety layer, run after each MPC tick: it hands the LLC either the MPC's targets or the
// emergency planner's stop (planning::EmergencyPlanner) along the centre line. It takes over
// (emergency: section of config/mpc.yaml) when
//   - the MPC has failed failed_ticks times in a row (at most its re-initialisation count),
//   - a plan from an estimated pose inside the track runs the body more than predicted_excess_m
//     past the real edge within its first predicted_stages stages (judged on the safety's own
//     track and the body's corners, not on the planner's bounds) and the stop, predicted over
//     the same time, would run it less far (mid-corner at speed a stop that must keep its
//     lateral acceleration within its friction circle runs wider than the plan: no safety), or
//   - the state estimate is not finite.
// A take-over is a safe stop: it holds until the end of the run (the car stands; driving on is
// an operator's decision, as on the car). The stop is planned each tick from the newest finite
// estimate, so a short burst of bad estimates does not leave it without a pose.
#include <memory>
#include <vector>

#include "planning/emergency_planner.hpp"
#include "sim/closed_loop/executor.hpp"
#include "sim/closed_loop/link.hpp"
#include "sim/closed_loop/messages.hpp"

namespace codrive::sim {

struct BodyGeometry {
  double edge_margin_m = 0.0;   ///< added back to the path's widths: the real edges
  double corner_length_m = 0.0;
  double corner_width_m = 0.0;
};

class SafetyComponent final : public Component {
 public:
  struct Links {
    Link<VehicleState>& estimate;
    Link<PlanMessage>& plan;
    Link<TargetsMessage>& targets;
  };
  SafetyComponent(const model::VehicleParams& vehicle, const planning::EmergencySettings& settings,
                  std::shared_ptr<const track::ReferencePath> track, const BodyGeometry& body, Links links);
  void step(double t_s) override;

  TakeOver cause() const { return cause_; }
  /// Largest body excess past the real edges over the first `stages` poses of a plan [m].
  double predictedExcess_m(const PlanMessage& plan, int stages) const;
  /// The same for the predicted poses of a stop, up to horizon_s after its start [m].
  double predictedExcess_m(const std::vector<track::FrenetPose>& poses, double dt_s, double horizon_s) const;

 private:
  planning::EmergencyPlanner emergency_;
  std::shared_ptr<const track::ReferencePath> track_;
  BodyGeometry body_;
  Links links_;
  TargetsMessage message_;
  std::vector<track::FrenetPose> stop_poses_;  ///< scratch: the stop's predicted poses
  std::uint64_t plans_seen_ = 0;
  TakeOver cause_ = TakeOver::kNone;
  bool have_pose_ = false;
  double s_m_ = 0.0, n_m_ = 0.0, mu_rad_ = 0.0, vx_mps_ = 0.0;  ///< newest finite estimate
};

}  // namespace codrive::sim
