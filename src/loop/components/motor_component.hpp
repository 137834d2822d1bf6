#pragma once
// The motor controller with traction control (control::MotorController) at 1 kHz: the LLC's
// newest wheel torque requests, limited to the slip band on the estimated wheel and ground
// speeds, go over the torque bus to the inverters; the slip ratios it saw go to the observers.
#include "control/motor_controller.hpp"
#include "control/wheel_geometry.hpp"
#include "loop/executor.hpp"
#include "loop/link_ends.hpp"
#include "loop/messages.hpp"

namespace codrive::sim {

class MotorComponent final : public Component {
 public:
  MotorComponent(const control::MotorControllerParams& params, const control::WheelGeometry& geometry,
                 double period_s, Receiver<TorqueMessage>& request, Receiver<VehicleState>& estimate,
                 Sender<TorqueMessage>& torque_bus, Sender<MotorReport>& report);
  void step(double t_s) override;

 private:
  control::MotorController motors_;
  control::WheelGeometry geometry_;
  double period_s_;  ///< the time step of the first tick
  double last_t_s_ = 1e300;
  Receiver<TorqueMessage>& request_;
  Receiver<VehicleState>& estimate_;
  Sender<TorqueMessage>& bus_;
  Sender<MotorReport>& report_;
};

}  // namespace codrive::sim
