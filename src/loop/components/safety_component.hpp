#pragma once
// The safety layer, run after each MPC tick: it hands the LLC either the MPC's targets or the
// emergency planner's stop (planning::EmergencyPlanner) along the centre line. It judges from
// what the car's computer has (the estimate and its stamp, the plans, its own track and the
// body's corners), never from the plant, and takes over (emergency: section of config/mpc.yaml,
// each cause a TakeOver) when
//   - the solver: the MPC has failed failed_ticks times in a row (at most its re-initialisation
//     count), or no new plan has come for plan_max_age_s;
//   - the plan: one from an estimated pose inside the track runs the body more than
//     predicted_excess_m past the real edge within its first predicted_stages stages and the
//     stop, predicted over the same time, would run it less far (mid-corner at speed a stop that
//     must keep its lateral acceleration within its friction circle runs wider than the plan:
//     no safety);
//   - the car: its estimated pose is off the poses the plans made tracking_lag_s ago (over
//     tracking_window_s) predicted for the estimate's stamp, off the nearest of them (the car
//     does not do what it is planned to do), by more than
//     tracking_n_m or tracking_mu_rad, or by more than tracking_leaving_n_m or
//     tracking_leaving_mu_rad while its own motion held for continue_horizon_s (speed and yaw
//     rate) runs the body more than tracking_leaving_excess_m past the edge and the stop from its
//     estimated state (its heading to the track, its speed, the friction circle) runs less far;
//   - the estimate: it is not finite, its stamp is older than estimate_max_age_s on the
//     safety's clock (it stopped coming), or it jumps more than estimate_jump_m away from its
//     own motion since the last (a localisation jump).
// A take-over is a safe stop: it holds until the end of the run (the car stands; driving on is
// an operator's decision, as on the car). The stop is planned each tick from the newest finite
// estimate less the jumps seen (EstimateWatch), so a short burst of bad estimates does not
// leave it without a pose and a jumped localisation does not steer the car towards the edge;
// without a new estimate the stop goes on along its own predicted poses (what the LLC was told
// to do is the best guess of what the car did). With emergency.enabled false it passes the MPC's
// plans unjudged (a comparison run).
#include <memory>
#include <vector>

#include "planning/emergency_planner.hpp"
#include "loop/components/estimate_watch.hpp"
#include "loop/components/plan_history.hpp"
#include "loop/executor.hpp"
#include "loop/link_ends.hpp"
#include "loop/messages.hpp"

namespace codrive::sim {

struct BodyGeometry {
  double corner_length_m = 0.0;
  double corner_width_m = 0.0;
};

class SafetyComponent final : public Component {
 public:
  struct Links {
    Receiver<VehicleState>& estimate;
    Receiver<PlanMessage>& plan;
    Sender<TargetsMessage>& targets;
  };
  SafetyComponent(const model::VehicleParams& vehicle, const planning::EmergencySettings& settings,
                  std::shared_ptr<const track::ReferencePath> track, const BodyGeometry& body, Links links);
  void step(double t_s) override;

  TakeOver cause() const { return cause_; }
  /// Whether a stop from the car's pose now stays on the centre line's curvature: over its
  /// braking distance at decel_mps2, v^2 kappa within lateral_accel_mps2 (a mission that ends
  /// stops where the stop can follow the track, not into a corner at speed).
  bool stopFitsAhead() const;
  /// A stop asked for from outside (the mission: its emergency stop, its laps done): taken over
  /// at the next step with that cause, unless it has already taken over. On the step's thread.
  void requestStop(TakeOver cause) {
    if (cause_ == TakeOver::kNone) cause_ = cause;
  }
  /// Largest body excess past the real edges over the first `stages` poses of a plan [m].
  double predictedExcess_m(const PlanMessage& plan, int stages) const;
  /// The same for the predicted poses of a stop, up to horizon_s after its start [m].
  double predictedExcess_m(const std::vector<track::FrenetPose>& poses, double dt_s, double horizon_s) const;
  /// The same for the car's own motion from estimate x held for horizon_s (speed, yaw rate) [m].
  double continuingExcess_m(const VehicleState& x, double horizon_s) const;

 private:
  TakeOver judge(double t_s, const VehicleState* est, bool fresh, double jump_m, const PlanMessage* plan,
                 bool new_plan);
  /// The car against the plans made tracking_lag_s ago, on a fresh estimate: far off them, or
  /// off them and leaving the track where a stop would not.
  bool departing(double t_s);
  void setPose(const VehicleState& x);
  double excessAt_m(const track::FrenetPose& f) const;

  planning::EmergencyPlanner emergency_;
  std::shared_ptr<const track::ReferencePath> track_;
  BodyGeometry body_;
  Links links_;
  EstimateWatch watch_;
  PlanHistory history_;
  TargetsMessage message_;
  std::vector<track::FrenetPose> stop_poses_;  ///< the newest stop's predicted poses
  double stop_t0_s_ = 0.0;                     ///< its start
  std::uint64_t plans_seen_ = 0;
  TakeOver cause_ = TakeOver::kNone;
  double grip_share_1_ = 1.0, braking_share_1_ = 1.0;  ///< of the stop's grip: what the car has shown
  bool have_pose_ = false;
  bool young_ = true;  ///< the newest trusted estimate is within estimate_max_age_s
  double s_m_ = 0.0, n_m_ = 0.0, mu_rad_ = 0.0, vx_mps_ = 0.0;  ///< where the stop starts from
};

}  // namespace codrive::sim
