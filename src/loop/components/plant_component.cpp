#include "loop/components/plant_component.hpp"

namespace codrive::sim {

PlantComponent::PlantComponent(const CarParams& params, double x_m, double y_m, double psi_rad, double period_s,
                               Links links, Fault fault)
    : car_(params), period_s_(period_s), links_(links), fault_(std::move(fault)) {
  car_.reset(x_m, y_m, psi_rad, 0.0);
  links_.sensors.prime(car_.truth());
  report_.truth = car_.truth();
  report_.outputs = car_.outputs();
  links_.truth.send(0.0, report_);
}

void PlantComponent::step(double t_s) {
  ActuatorCommand cmd;  // before the first command arrives: straight wheels, no torque
  if (const SteeringMessage* steering = links_.steering.receive(t_s)) cmd.steering_rad = steering->steering_rad;
  if (const TorqueMessage* torque = links_.torque.receive(t_s)) cmd.torque_nm = torque->torque_nm;
  if (fault_) fault_(t_s, car_, cmd);
  car_.step(cmd, period_s_);
  const double t_next = t_s + period_s_;
  VehicleState truth = car_.truth();
  truth.t_s = t_next;  // the executor's clock, not the car's accumulated one
  links_.sensors.send(t_next, truth);
  report_.t_s = t_next;
  report_.truth = truth;
  report_.outputs = car_.outputs();
  report_.applied = cmd;
  report_.motor_torque_nm = car_.state().motor_torque_nm;
  report_.brake_torque_nm = car_.state().brake_torque_nm;
  links_.truth.send(t_next, report_);
}

}  // namespace codrive::sim
