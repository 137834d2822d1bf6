#include "sim/closed_loop/components/mpc_component.hpp"

#include <algorithm>

namespace codrive::sim {

namespace X = model::X;

double predictedExcess_m(const model::VehicleParams& p, const planning::MpcPlan& plan, const track::ReferencePath& track,
                         int stages) {
  double worst = 0.0;
  for (int k = 0; k < std::min<int>(stages, plan.x.size()); ++k) {
    const double s = plan.s_m[k];
    const model::ConstraintsT<double> g =
        model::pathConstraints(p, plan.x[k], model::PathPoint{track.curvature(s), track.widthLeft(s), track.widthRight(s)});
    for (int i = model::G::kLeftPlus; i <= model::G::kRightMinus; ++i) worst = std::max(worst, g(i));
  }
  return worst;
}

MpcComponent::MpcComponent(const model::VehicleParams& vehicle, const planning::MpcSettings& settings,
                           const planning::Raceline& line, std::shared_ptr<const track::ReferencePath> track,
                           Link<VehicleState>& estimate, Link<PlanMessage>& plan)
    : vehicle_(vehicle),
      settings_(settings),
      track_(track),
      mpc_(vehicle, settings, line, track),
      estimate_(estimate),
      plan_link_(plan) {}

void MpcComponent::step(double t_s) {
  const VehicleState* est = estimate_.receive(t_s);
  if (!est) return;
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
  const planning::MpcPlan& plan = mpc_.step(e);
  have_plan_ = true;
  PlanMessage& m = message_;
  m.t_s = t_s;
  m.ok = plan.ok;
  m.consecutive_failures = plan.consecutive_failures;
  m.solve_time_s = plan.solve_time_s;
  m.predicted_excess_m = predictedExcess_m(vehicle_, plan, *track_, 12);
  m.s_m = f.s_m;
  m.n_m = f.n_m;
  m.mu_rad = f.mu_rad;
  m.vx_mps = est->vx_mps;
  m.targets = planning::MpcCurv::targets(vehicle_, settings_, plan);
  plan_link_.send(t_s, m);
}

}  // namespace codrive::sim
