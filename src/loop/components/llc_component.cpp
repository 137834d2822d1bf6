#include "loop/components/llc_component.hpp"

#include <chrono>

namespace codrive::sim {

LlcComponent::LlcComponent(std::unique_ptr<control::LowLevelController> llc, Links links)
    : llc_(std::move(llc)), links_(links) {}

void LlcComponent::step(double t_s) {
  const VehicleState* est = links_.estimate.receive(t_s);
  if (!est) return;
  const TargetsMessage* targets = links_.targets.receive(t_s);
  if (targets && links_.targets.deliveredCount() != trajectories_seen_) {
    trajectories_seen_ = links_.targets.deliveredCount();
    llc_->setTrajectory(targets->targets);
  }
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const ActuatorCommand cmd = llc_->step(t_s, *est);
  report_.compute_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  links_.steering.send(t_s, SteeringMessage{t_s, cmd.steering_rad});
  links_.torque_request.send(t_s, TorqueMessage{t_s, cmd.torque_nm});
  report_.t_s = t_s;
  report_.estimate_vx_mps = est->vx_mps;
  report_.command = cmd;
  report_.diagnostics = llc_->diagnostics();
  links_.report.send(t_s, report_);
}

}  // namespace codrive::sim
