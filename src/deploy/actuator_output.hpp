#pragma once
// The car's computer's last step (drive, after the motor controller at 1 kHz): the newest
// steering command of the LLC and wheel torques of the motor controller become one actuator
// command in the car's profile: per-wheel torques as they are; axle torques as each axle's sum
// (an ADS-DV has one motor per axle: the torque-vectoring moment is lost); speed and steering
// (Ackermann, a car with its own speed control) as the targets' speed and acceleration a lead
// ahead of the command's time, from the newest targets.
#include "loop/car_messages.hpp"
#include "loop/executor.hpp"
#include "loop/link_ends.hpp"
#include "loop/messages.hpp"

namespace codrive::deploy {

class ActuatorOutput final : public sim::Component {
 public:
  struct Links {
    sim::Receiver<sim::SteeringMessage>& steering;
    sim::Receiver<sim::TorqueMessage>& torque;
    sim::Receiver<sim::TargetsMessage>& targets;  ///< read for the Ackermann profile only
    sim::Sender<sim::ActuatorsMessage>& actuators;
  };
  /// lead_s: how far ahead of its time the Ackermann profile's speed is taken from the targets.
  ActuatorOutput(sim::ActuatorProfile profile, double lead_s, Links links);
  void step(double t_s) override;

 private:
  sim::ActuatorProfile profile_;
  double lead_s_;
  Links links_;
  sim::ActuatorsMessage message_;
};

/// The targets' speed and acceleration at t_s, linearly between samples (held at the ends).
void targetSpeedAt(const TargetTrajectory& targets, double t_s, double& speed_mps, double& acceleration_mps2);

}  // namespace codrive::deploy
