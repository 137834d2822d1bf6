#include "sim/closed_loop/components/mpc_component.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/time_bracket.hpp"
#include "planning/state_predictor.hpp"

namespace codrive::sim {

namespace X = model::X;

MpcComponent::MpcComponent(const model::VehicleParams& vehicle, const planning::MpcSettings& settings,
                           const planning::Raceline& line, std::shared_ptr<const track::ReferencePath> track,
                           Link<VehicleState>& estimate, Link<PlanMessage>& plan, const LatencyPrediction& latency,
                           const planning::GripCorrectionSettings& grip)
    : vehicle_(vehicle),
      settings_(settings),
      track_(track),
      mpc_(vehicle, settings, line, track),
      latency_(latency),
      estimate_(estimate),
      plan_link_(plan),
      braking_grip_(grip.braking),
      lateral_grip_(grip.lateral),
      tyre_grip_(grip.tyre) {
  // a cautious start plans the first corners with less grip already
  mpc_.setGripFactors(braking_grip_.factor(), overallGripFactor());
}

namespace {

/// What a sent plan predicted for time t_s: its a_x, its v_x r (the lateral acceleration of a
/// steady corner) and its v_x (NaN outside it).
struct PlannedAcceleration {
  double ax_mps2 = std::numeric_limits<double>::quiet_NaN();
  double vr_mps2 = std::numeric_limits<double>::quiet_NaN();
  double vx_mps = std::numeric_limits<double>::quiet_NaN();
};
PlannedAcceleration plannedAt(const TargetTrajectory& t, double t_s) {
  const core::TimeBracket b = core::bracket(t.t_s, t_s);
  if (!b.valid) return {};
  return {b.at(t.ax_mps2), b.at(t.vx_mps) * b.at(t.r_radps), b.at(t.vx_mps)};
}

}  // namespace

void MpcComponent::step(double t_s) {
  const VehicleState* est = estimate_.receive(t_s);
  // no estimate, or a non-finite one (the safety layer stops the car): nothing to plan from,
  // and nothing the warm start should take in
  if (!est || !finiteEstimate(*est)) return;
  const track::FrenetPose f = track_->project(est->x_m, est->y_m, est->psi_rad, s_est_m_);
  s_est_m_ = f.s_m;
  planning::MpcEstimate e;
  e.t_s = t_s;
  e.s_m = f.s_m;
  e.x << f.n_m, f.mu_rad, est->vx_mps, est->vy_mps, est->r_radps, 0.0, est->delta_rad;
  // F_M is the planner's virtual input: continue it from the previous plan
  const planning::MpcPlan& prev = mpc_.plan();
  e.x(X::kFm) = have_plan_ ? prev.x[1](X::kFm) * (1.0 / settings_.time_scaling) +
                                 prev.x[0](X::kFm) * (1.0 - 1.0 / settings_.time_scaling)
                           : 0.0;
  if (latency_.predict) {
    // measured at its stamp, acted on computation_s from now: start from the model's state then.
    // F_M and delta are the planner's own commands (held by the LLC): continued from the
    // previous plan, so the new plan starts from the command in force when it acts, not from
    // a steering angle that lags it by the actuator's dead time and response
    planning::PredictedState from;
    from.t_s = est->t_s;
    from.s_m = e.s_m;
    from.x = e.x;
    from.x(X::kFm) = planning::planLiftedStateAt(prev, from.t_s, X::kFm, e.x(X::kFm));  // prev: empty at first
    from.x(X::kDelta) = planning::planLiftedStateAt(prev, from.t_s, X::kDelta, e.x(X::kDelta));
    planning::PredictorSettings ps;
    ps.low_speed = settings_.low_speed;
    const track::ReferencePath& track = *track_;
    const planning::PredictedState to = planning::predictState(
        vehicle_, ps, [&track](double s) { return track.curvature(s); }, prev, from,
        t_s + latency_.computation_s);
    e.t_s = to.t_s;
    e.s_m = to.s_m;
    e.x = to.x;
  }
  if (have_plan_) {
    // what the plan in force predicted for the estimate's time, against what the car did then
    const PlannedAcceleration planned = plannedAt(message_.targets, est->t_s);
    const double dt_s = t_s - t_last_s_;
    // the plans' limits at the speed, with the factors they were made with: lambda / the overall
    // factor for the combined acceleration, and of it the braking factor's share for braking
    const double overall = overallGripFactor();
    const double overall_limit = planning::gripLimit_mps2(vehicle_, planned.vx_mps) / overall;
    braking_grip_.update(dt_s, -planned.ax_mps2, -est->ax_mps2, overall_limit / braking_grip_.factor());
    // the IMU's combined acceleration, not v_x r: the yaw loop holds r on the plan's while a car
    // short of grip slides wide
    lateral_grip_.update(dt_s, std::hypot(planned.ax_mps2, planned.vr_mps2), std::hypot(est->ax_mps2, est->ay_mps2),
                         overall_limit, overall);
    tyre_grip_.update(vehicle_, dt_s, est->vx_mps, est->vy_mps, est->r_radps, est->delta_rad, est->ax_mps2,
                      est->ay_mps2);
    mpc_.setGripFactors(braking_grip_.factor(), overallGripFactor());
  }
  t_last_s_ = t_s;
  const planning::MpcPlan& plan = mpc_.step(e);
  have_plan_ = true;
  PlanMessage& m = message_;
  m.t_s = t_s;
  m.ok = plan.ok;
  m.outcome = plan.outcome;
  m.qp_iterations = plan.qp_iterations;
  m.consecutive_failures = plan.consecutive_failures;
  m.solve_time_s = plan.solve_time_s;
  m.s_m = f.s_m;
  m.n_m = f.n_m;
  m.mu_rad = f.mu_rad;
  m.vx_mps = est->vx_mps;
  m.grip_factor_1 = braking_grip_.factor();
  m.lateral_grip_factor_1 = overallGripFactor();
  m.plan_s_m.resize(plan.x.size());
  m.plan_n_m.resize(plan.x.size());
  m.plan_mu_rad.resize(plan.x.size());
  for (std::size_t k = 0; k < plan.x.size(); ++k) {
    m.plan_s_m[k] = plan.s_m[k];
    m.plan_n_m[k] = plan.x[k](X::kN);
    m.plan_mu_rad[k] = plan.x[k](X::kMu);
  }
  planning::MpcCurv::targets(vehicle_, settings_, plan, m.targets);  // in place: no allocation per tick
  m.first_input = plan.u.front();
  plan_link_.send(t_s, m);
}

}  // namespace codrive::sim
