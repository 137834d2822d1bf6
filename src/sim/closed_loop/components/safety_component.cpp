#include "sim/closed_loop/components/safety_component.hpp"

#include <algorithm>
#include <cmath>

#include "sim/closed_loop/lap_monitor.hpp"

namespace codrive::sim {

SafetyComponent::SafetyComponent(const model::VehicleParams& vehicle, const planning::EmergencySettings& settings,
                                 std::shared_ptr<const track::ReferencePath> track, const BodyGeometry& body,
                                 Links links)
    : emergency_(vehicle, settings), track_(std::move(track)), body_(body), links_(links) {}

double SafetyComponent::predictedExcess_m(const PlanMessage& plan, int stages) const {
  const std::size_t n = std::min({plan.plan_s_m.size(), plan.plan_n_m.size(), plan.plan_mu_rad.size(),
                                  static_cast<std::size_t>(std::max(stages, 0))});
  double worst = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double e = bodyExcess_m(*track_, plan.plan_s_m[k], plan.plan_n_m[k], plan.plan_mu_rad[k],
                                  body_.edge_margin_m, body_.corner_length_m, body_.corner_width_m);
    worst = std::max(worst, std::isfinite(e) ? e : 1e9);  // a non-finite plan leaves nothing safe
  }
  return worst;
}

double SafetyComponent::predictedExcess_m(const std::vector<track::FrenetPose>& poses, double dt_s,
                                          double horizon_s) const {
  double worst = 0.0;
  for (std::size_t k = 0; k < poses.size() && k * dt_s <= horizon_s + 1e-9; ++k) {
    const double e = bodyExcess_m(*track_, poses[k].s_m, poses[k].n_m, poses[k].mu_rad, body_.edge_margin_m,
                                  body_.corner_length_m, body_.corner_width_m);
    worst = std::max(worst, std::isfinite(e) ? e : 1e9);
  }
  return worst;
}

void SafetyComponent::step(double t_s) {
  const planning::EmergencySettings& c = emergency_.settings();
  const VehicleState* est = links_.estimate.receive(t_s);
  const bool finite = est && finiteEstimate(*est);
  if (finite) {
    const track::FrenetPose f = have_pose_ ? track_->project(est->x_m, est->y_m, est->psi_rad, s_m_)
                                           : track_->project(est->x_m, est->y_m, est->psi_rad);
    s_m_ = f.s_m;
    n_m_ = f.n_m;
    mu_rad_ = f.mu_rad;
    vx_mps_ = est->vx_mps;
    have_pose_ = true;
  }
  const PlanMessage* plan = links_.plan.receive(t_s);
  const bool new_plan = plan && links_.plan.deliveredCount() != plans_seen_;
  if (new_plan) plans_seen_ = links_.plan.deliveredCount();

  if (cause_ == TakeOver::kNone) {
    if (est && !finite) {
      cause_ = TakeOver::kNonFiniteEstimate;
    } else if (new_plan && plan->consecutive_failures >= c.failed_ticks) {
      cause_ = TakeOver::kMpcFailures;
    } else if (new_plan && have_pose_) {
      // judged only from a pose inside the track: outside, any plan back runs past the edge first
      const bool inside = bodyExcess_m(*track_, s_m_, n_m_, mu_rad_, body_.edge_margin_m, body_.corner_length_m,
                                       body_.corner_width_m) == 0.0;
      const double plan_excess_m = inside ? predictedExcess_m(*plan, c.predicted_stages) : 0.0;
      if (plan_excess_m > c.predicted_excess_m) {
        emergency_.plan(t_s, *track_, s_m_, n_m_, mu_rad_, vx_mps_, &stop_poses_);
        const auto& ts = plan->targets.t_s;
        const double judged_s = ts.size() > 1 ? (ts.back() - ts.front()) * c.predicted_stages / (ts.size() - 1) : 0.0;
        if (predictedExcess_m(stop_poses_, c.dt_s, judged_s) < plan_excess_m) cause_ = TakeOver::kPlanLeavesTrack;
      }
    }
  }
  TargetsMessage& m = message_;
  m.t_s = t_s;
  if (cause_ != TakeOver::kNone) {
    m.emergency = true;
    m.cause = cause_;
    m.computation_time_s = 0.0;  // a few microseconds beside the MPC's solve
    m.targets = emergency_.plan(t_s, *track_, s_m_, n_m_, mu_rad_, vx_mps_);
    links_.targets.send(t_s, m);
  } else if (new_plan) {
    m.emergency = false;
    m.cause = TakeOver::kNone;
    m.t_s = plan->t_s;
    m.computation_time_s = plan->solve_time_s;
    m.targets = plan->targets;
    links_.targets.send(t_s, m);
  }
}

}  // namespace codrive::sim
