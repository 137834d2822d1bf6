#include "sim/closed_loop/components/safety_component.hpp"

#include "sim/closed_loop/lap_monitor.hpp"

namespace codrive::sim {

SafetyComponent::SafetyComponent(const model::VehicleParams& vehicle, std::shared_ptr<const track::ReferencePath> track,
                                 const BodyGeometry& body, Link<PlanMessage>& plan, Link<TargetsMessage>& targets)
    : emergency_(vehicle), track_(track), body_(body), plan_(plan), targets_(targets) {}

void SafetyComponent::step(double t_s) {
  const PlanMessage* plan = plan_.receive(t_s);
  if (!plan || plan_.deliveredCount() == plans_seen_) return;  // judges each plan once
  plans_seen_ = plan_.deliveredCount();
  const planning::EmergencySettings& e = emergency_.settings();
  const bool failing = plan->consecutive_failures >= e.failed_ticks;
  const double excess =
      bodyExcess_m(*track_, plan->s_m, plan->n_m, plan->mu_rad, body_.edge_margin_m, body_.corner_length_m,
                   body_.corner_width_m);
  const bool unsafe =
      failing || (!in_emergency_ && excess == 0.0 && plan->predicted_excess_m > e.predicted_excess_m);
  TargetsMessage& m = message_;
  m.t_s = plan->t_s;
  m.computation_time_s = plan->solve_time_s;
  if (unsafe || (in_emergency_ && t_s < emergency_until_s_)) {
    if (unsafe) emergency_until_s_ = t_s + e.hold_s;
    in_emergency_ = true;
    m.targets = emergency_.plan(t_s, *track_, plan->s_m, plan->n_m, plan->mu_rad, plan->vx_mps);
  } else {
    in_emergency_ = false;
    m.targets = plan->targets;
  }
  m.emergency = in_emergency_;
  targets_.send(t_s, m);
}

}  // namespace codrive::sim
