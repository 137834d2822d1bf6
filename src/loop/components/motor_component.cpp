#include "loop/components/motor_component.hpp"

namespace codrive::sim {

MotorComponent::MotorComponent(const control::MotorControllerParams& params, const control::WheelGeometry& geometry,
                               double period_s, Receiver<TorqueMessage>& request, Receiver<VehicleState>& estimate,
                               Sender<TorqueMessage>& torque_bus, Sender<MotorReport>& report)
    : motors_(params), geometry_(geometry), period_s_(period_s), request_(request), estimate_(estimate),
      bus_(torque_bus), report_(report) {}

void MotorComponent::step(double t_s) {
  const VehicleState* est = estimate_.receive(t_s);
  const TorqueMessage* request = request_.receive(t_s);
  if (!est) return;
  // the time since the last tick, from the clock it is given (nominally one period)
  const double dt_s = last_t_s_ < t_s ? t_s - last_t_s_ : period_s_;
  last_t_s_ = t_s;
  const WheelArray zero{};
  const WheelArray ground =
      control::wheelGroundSpeeds(est->vx_mps, est->vy_mps, est->r_radps, est->delta_rad, geometry_);
  bus_.send(t_s, TorqueMessage{t_s, motors_.step(request ? request->torque_nm : zero, est->omega_radps, ground,
                                                 dt_s)});
  report_.send(t_s, MotorReport{t_s, motors_.status().slip_ratio_1});
}

}  // namespace codrive::sim
