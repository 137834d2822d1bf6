#include "loop/components/safety_component.hpp"

#include <algorithm>
#include <cmath>

#include "loop/lap_monitor.hpp"

namespace codrive::sim {

namespace {
/// How far below the frozen estimate's a_x the stop's targets stay without an estimate [m/s^2]:
/// the LLC's acceleration error then never turns positive.
constexpr double kFrozenBrakeMargin_mps2 = 1.0;
}  // namespace

SafetyComponent::SafetyComponent(const model::VehicleParams& vehicle, const planning::EmergencySettings& settings,
                                 std::shared_ptr<const track::ReferencePath> track, const BodyGeometry& body,
                                 Links links)
    : emergency_(vehicle, settings),
      track_(std::move(track)),
      body_(body),
      links_(links),
      watch_(settings.estimate_jump_m) {}

double SafetyComponent::excessAt_m(const track::FrenetPose& f) const {
  const double e = bodyExcess_m(*track_, f.s_m, f.n_m, f.mu_rad, track_->marginAt(f.s_m), body_.corner_length_m,
                                body_.corner_width_m);
  return std::isfinite(e) ? e : 1e9;  // a non-finite pose leaves nothing safe
}

double SafetyComponent::predictedExcess_m(const PlanMessage& plan, int stages) const {
  const std::size_t n = std::min({plan.plan_s_m.size(), plan.plan_n_m.size(), plan.plan_mu_rad.size(),
                                  static_cast<std::size_t>(std::max(stages, 0))});
  double worst = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    worst = std::max(worst, excessAt_m({plan.plan_s_m[k], plan.plan_n_m[k], plan.plan_mu_rad[k]}));
  return worst;
}

double SafetyComponent::predictedExcess_m(const std::vector<track::FrenetPose>& poses, double dt_s,
                                          double horizon_s) const {
  double worst = 0.0;
  for (std::size_t k = 0; k < poses.size() && k * dt_s <= horizon_s + 1e-9; ++k)
    worst = std::max(worst, excessAt_m(poses[k]));
  return worst;
}

double SafetyComponent::continuingExcess_m(const VehicleState& x, double horizon_s) const {
  const double dt_s = emergency_.settings().dt_s;
  double worst = 0.0, s_m = s_m_;
  for (int k = 0; k * dt_s <= horizon_s + 1e-9; ++k) {
    const VehicleState y = movedOn(x, k * dt_s);
    const track::FrenetPose f = track_->project(y.x_m, y.y_m, y.psi_rad, s_m);
    s_m = f.s_m;
    worst = std::max(worst, excessAt_m(f));
  }
  return worst;
}

bool SafetyComponent::stopFitsAhead() const {
  if (!have_pose_) return false;
  const planning::EmergencySettings& c = emergency_.settings();
  const double v2_mps2 = vx_mps_ * vx_mps_;
  const double distance_m = v2_mps2 / (2.0 * c.decel_mps2);
  for (double ds = 0.0; ds <= distance_m + 1.0; ds += 0.5) {
    const double v2_there = std::max(v2_mps2 - 2.0 * c.decel_mps2 * ds, 0.0);
    if (v2_there * std::abs(track_->curvature(s_m_ + ds)) > c.lateral_accel_mps2) return false;
  }
  return true;
}

void SafetyComponent::setPose(const VehicleState& x) {
  const track::FrenetPose f =
      have_pose_ ? track_->project(x.x_m, x.y_m, x.psi_rad, s_m_) : track_->project(x.x_m, x.y_m, x.psi_rad);
  s_m_ = f.s_m;
  n_m_ = f.n_m;
  mu_rad_ = f.mu_rad;
  vx_mps_ = x.vx_mps;
  have_pose_ = true;
}

TakeOver SafetyComponent::judge(double t_s, const VehicleState* est, bool fresh, double jump_m,
                                const PlanMessage* plan, bool new_plan) {
  const planning::EmergencySettings& c = emergency_.settings();
  // the estimate
  if (est && !finiteEstimate(*est)) return TakeOver::kNonFiniteEstimate;
  if (jump_m > c.estimate_jump_m) return TakeOver::kEstimateJump;
  if (watch_.has() && t_s - watch_.trusted().t_s > c.estimate_max_age_s) return TakeOver::kStaleEstimate;
  // the solver
  if (new_plan && plan->consecutive_failures >= c.failed_ticks) return TakeOver::kMpcFailures;
  if (plan && t_s - plan->t_s > c.plan_max_age_s) return TakeOver::kNoPlan;
  if (!have_pose_) return TakeOver::kNone;
  // the plan, judged only from a pose inside the track: outside, any plan back runs past the
  // edge first
  const bool inside = excessAt_m({s_m_, n_m_, mu_rad_}) == 0.0;
  if (new_plan && inside) {
    const double plan_excess_m = predictedExcess_m(*plan, c.predicted_stages);
    if (plan_excess_m > c.predicted_excess_m) {
      emergency_.plan(t_s, *track_, s_m_, n_m_, mu_rad_, vx_mps_, &stop_poses_, grip_share_1_, braking_share_1_);
      const auto& ts = plan->targets.t_s;
      const double judged_s = ts.size() > 1 ? (ts.back() - ts.front()) * c.predicted_stages / (ts.size() - 1) : 0.0;
      if (predictedExcess_m(stop_poses_, c.dt_s, judged_s) < plan_excess_m) return TakeOver::kPlanLeavesTrack;
    }
  }
  // the car against the plan it was given (a car that cannot follow its plans: grip, steering,
  // a motor); the stop is judged from the estimated state: its heading to the track, its speed
  // and the stop's friction circle
  if (fresh && departing(t_s)) return TakeOver::kDepartsFromPlan;
  return TakeOver::kNone;
}

bool SafetyComponent::departing(double t_s) {
  const planning::EmergencySettings& c = emergency_.settings();
  const double made_by_s = t_s - c.tracking_lag_s;
  const PlanOffset off =
      history_.offset(made_by_s - c.tracking_window_s, made_by_s, watch_.trusted().t_s, n_m_, mu_rad_);
  if (!off.valid) return false;
  if (std::abs(off.n_m) > c.tracking_n_m || std::abs(off.mu_rad) > c.tracking_mu_rad) return true;  // far off
  if (!(std::abs(off.n_m) > c.tracking_leaving_n_m || std::abs(off.mu_rad) > c.tracking_leaving_mu_rad)) return false;
  // off its plans: leaving, where its own motion runs past the edge and a stop would not as far
  const double continuing_m = continuingExcess_m(watch_.trusted(), c.continue_horizon_s);
  if (!(continuing_m > c.tracking_leaving_excess_m)) return false;
  emergency_.plan(t_s, *track_, s_m_, n_m_, mu_rad_, vx_mps_, &stop_poses_, grip_share_1_, braking_share_1_);
  return predictedExcess_m(stop_poses_, c.dt_s, c.horizon_s) < continuing_m;
}

void SafetyComponent::step(double t_s) {
  const planning::EmergencySettings& c = emergency_.settings();
  const VehicleState* est = links_.estimate.receive(t_s);
  const bool fresh = est && finiteEstimate(*est) && (!watch_.has() || est->t_s > watch_.trusted().t_s);
  const double jump_m = fresh ? watch_.update(*est) : 0.0;
  const PlanMessage* plan = links_.plan.receive(t_s);
  const bool new_plan = plan && links_.plan.deliveredCount() != plans_seen_;
  if (new_plan) plans_seen_ = links_.plan.deliveredCount();

  if (new_plan && cause_ == TakeOver::kNone) {
    // the grip the car has shown MPC-Curv (1 where its stack has no grip observer), for the stop
    grip_share_1_ = 1.0 / std::max(plan->lateral_grip_factor_1, 1.0);
    braking_share_1_ = grip_share_1_ / std::max(plan->grip_factor_1, 1.0);
  }
  if (c.enabled) {
    // where a stop would start: the newest trusted estimate while it is young; else, stopping,
    // along the stop's own predicted poses; else the estimate moved on from its stamp
    young_ = watch_.has() && t_s - watch_.trusted().t_s <= c.estimate_max_age_s;
    if (fresh && young_) {
      setPose(watch_.trusted());
    } else if (!young_ && cause_ != TakeOver::kNone && !stop_poses_.empty()) {
      const auto k = static_cast<std::size_t>(
          std::clamp(std::lround((t_s - stop_t0_s_) / c.dt_s), 0L, static_cast<long>(stop_poses_.size()) - 1));
      s_m_ = stop_poses_[k].s_m;
      n_m_ = stop_poses_[k].n_m;
      mu_rad_ = stop_poses_[k].mu_rad;
      vx_mps_ = message_.targets.vx_mps[k];
    } else if (!young_ && watch_.has()) {
      setPose(watch_.deadReckoned(t_s));
    }
    if (cause_ == TakeOver::kNone) cause_ = judge(t_s, est, fresh, jump_m, plan, new_plan);
  }
  if (new_plan) history_.add(*plan);  // after the judgement: a car is judged against older plans

  TargetsMessage& m = message_;
  m.t_s = t_s;
  if (cause_ != TakeOver::kNone) {
    m.emergency = true;
    m.cause = cause_;
    m.computation_time_s = 0.0;  // a few microseconds beside the MPC's solve
    m.targets = emergency_.plan(t_s, *track_, s_m_, n_m_, mu_rad_, vx_mps_, &stop_poses_, grip_share_1_, braking_share_1_);
    stop_t0_s_ = t_s;
    if (!young_ && watch_.has()) {
      // no estimate: the LLC's acceleration loop runs on the frozen a_x, and a target above it
      // integrates into drive torque (a car that stood up again); held below it the braking
      // only grows, and regenerative braking fades at standstill: it cannot reverse the car
      const double hold_mps2 = watch_.trusted().ax_mps2 - kFrozenBrakeMargin_mps2;
      for (double& ax : m.targets.ax_mps2) ax = std::min(ax, hold_mps2);
    }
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
