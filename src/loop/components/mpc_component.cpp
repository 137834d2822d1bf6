#include "loop/components/mpc_component.hpp"

namespace codrive::sim {

namespace X = model::X;

MpcComponent::MpcComponent(const model::VehicleParams& vehicle, const planning::MpcSettings& settings,
                           const planning::Raceline& line, std::shared_ptr<const track::ReferencePath> track,
                           Receiver<VehicleState>& estimate, Sender<PlanMessage>& plan, const LatencyPrediction& latency,
                           const planning::GripCorrectionSettings& grip)
    : vehicle_(vehicle),
      settings_(settings),
      track_(track),
      mpc_(vehicle, settings, line, track),
      latency_(latency),
      estimate_(estimate),
      plan_link_(plan),
      grip_(grip) {
  // a cautious start plans the first corners with less grip already
  mpc_.setGripFactors(grip_.braking(), grip_.overall());
}

void MpcComponent::step(double t_s) {
  const VehicleState* est = estimate_.receive(t_s);
  // no estimate, or a non-finite one (the safety layer stops the car): nothing to plan from,
  // and nothing the warm start should take in
  if (!est || !finiteEstimate(*est)) return;
  const track::FrenetPose f = track_->project(est->x_m, est->y_m, est->psi_rad, s_est_m_);
  s_est_m_ = f.s_m;
  planning::MeasuredState measured;
  measured.t_s = est->t_s;
  measured.s_m = f.s_m;
  measured.x << f.n_m, f.mu_rad, est->vx_mps, est->vy_mps, est->r_radps, 0.0, est->delta_rad;
  const planning::MpcEstimate e =
      planning::mpcStart(vehicle_, settings_, *track_, mpc_.plan(), have_plan_, t_s, measured, latency_);
  if (have_plan_) {
    // what the plan in force predicted for the estimate's time, against what the car did then
    grip_.update(vehicle_, t_s - t_last_s_, message_.targets, est->t_s,
                 {est->vx_mps, est->vy_mps, est->r_radps, est->delta_rad, est->ax_mps2, est->ay_mps2});
    mpc_.setGripFactors(grip_.braking(), grip_.overall());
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
  m.grip_factor_1 = grip_.braking();
  m.lateral_grip_factor_1 = grip_.overall();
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
