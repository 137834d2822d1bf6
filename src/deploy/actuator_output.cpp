#include "deploy/actuator_output.hpp"

#include <algorithm>

namespace codrive::deploy {

void targetSpeedAt(const TargetTrajectory& targets, double t_s, double& speed_mps, double& acceleration_mps2) {
  const auto& ts = targets.t_s;
  if (ts.empty()) return;
  const auto hi = std::upper_bound(ts.begin(), ts.end(), t_s);
  if (hi == ts.begin() || hi == ts.end()) {
    const std::size_t k = hi == ts.begin() ? 0 : ts.size() - 1;
    speed_mps = targets.vx_mps[k];
    acceleration_mps2 = targets.ax_mps2[k];
    return;
  }
  const auto k = static_cast<std::size_t>(hi - ts.begin());
  const double w = (t_s - ts[k - 1]) / (ts[k] - ts[k - 1]);
  speed_mps = (1.0 - w) * targets.vx_mps[k - 1] + w * targets.vx_mps[k];
  acceleration_mps2 = (1.0 - w) * targets.ax_mps2[k - 1] + w * targets.ax_mps2[k];
}

ActuatorOutput::ActuatorOutput(sim::ActuatorProfile profile, double lead_s, Links links)
    : profile_(profile), lead_s_(lead_s), links_(links) {
  message_.profile = profile;
}

void ActuatorOutput::step(double t_s) {
  const sim::SteeringMessage* steering = links_.steering.receive(t_s);
  const sim::TorqueMessage* torque = links_.torque.receive(t_s);
  if (!steering || !torque) return;  // nothing commanded yet: the car's own failsafe holds it
  sim::ActuatorsMessage& m = message_;
  m.t_s = torque->t_s;
  m.steering_t_s = steering->t_s;
  m.steering_rad = steering->steering_rad;
  m.wheel_torque_nm = torque->torque_nm;
  m.axle_torque_nm = {torque->torque_nm[kFL] + torque->torque_nm[kFR], torque->torque_nm[kRL] + torque->torque_nm[kRR]};
  if (profile_ == sim::ActuatorProfile::kAckermann) {
    if (const sim::TargetsMessage* targets = links_.targets.receive(t_s))
      targetSpeedAt(targets->targets, t_s + lead_s_, m.speed_mps, m.acceleration_mps2);
  }
  links_.actuators.send(t_s, m);
}

}  // namespace codrive::deploy
