#pragma once
// The car's side of the actuator command (plant serve, on the plant's thread before the plant):
// the newest command, after the torque bus, as the car's wheel torques in its profile (axle
// torques split equally left and right; Ackermann through the car's own speed control on its
// wheel speeds, as a car's own controller measures them), and the
// car's own failsafe: once a first command has come, a gap of more than timeout_s without a new
// one is a lost computer, and the car brakes with full regenerative torque (the motors' limit,
// fading at standstill as the powertrain does), steering held, until the run ends. The failsafe
// is latched: a computer that comes back does not drive the car again.
#include <string>

#include "loop/car_messages.hpp"
#include "loop/executor.hpp"
#include "loop/link_ends.hpp"
#include "loop/messages.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::deploy {

class CarActuators final : public sim::Component {
 public:
  struct Links {
    sim::Receiver<sim::ActuatorsMessage>& actuators;  ///< after the torque bus
    sim::Receiver<VehicleState>& sensors;             ///< the car's sensors: its wheel speeds (speed control)
    sim::Sender<sim::TorqueMessage>& torque;          ///< to the plant's motors
  };
  CarActuators(const sim::CarParams& car, double timeout_s, Links links);
  void step(double t_s) override;

  bool failsafe() const { return failsafe_; }
  double failsafeSince_s() const { return failsafe_since_s_; }

 private:
  WheelArray wheelTorques(const sim::ActuatorsMessage& m, double vx_mps) const;

  double mass_kg_, wheel_radius_m_, torque_max_nm_, timeout_s_;
  Links links_;
  std::uint64_t seen_ = 0;
  double last_new_s_ = 0.0, failsafe_since_s_ = -1.0;
  bool failsafe_ = false;
};

}  // namespace codrive::deploy
