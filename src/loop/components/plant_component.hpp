#pragma once
// The plant (sim::Car) at 1 kHz: applies the steering and torque commands as they arrive over
// their links, advances the car by one period and publishes the true state to the sensors link
// (the estimator's input) and, with the car's internals, to the truth link (observers only).
// A plant fault, when given, may change the car and the commands before each step (tests of
// the safety layer: LoopFaults::plant).
#include <functional>

#include "sim/car/car.hpp"
#include "loop/executor.hpp"
#include "loop/link_ends.hpp"
#include "loop/messages.hpp"

namespace codrive::sim {

class PlantComponent final : public Component {
 public:
  struct Links {
    Receiver<SteeringMessage>& steering;
    Receiver<TorqueMessage>& torque;
    Sender<VehicleState>& sensors;
    Sender<PlantReport>& truth;
  };
  using Fault = std::function<void(double t_s, Car& car, ActuatorCommand& applied)>;
  /// Places the car at rest at the pose and publishes that state as the one before the start.
  PlantComponent(const CarParams& params, double x_m, double y_m, double psi_rad, double period_s, Links links,
                 Fault fault = {});
  void step(double t_s) override;

 private:
  Car car_;
  double period_s_;
  Links links_;
  Fault fault_;
  PlantReport report_;
};

}  // namespace codrive::sim
