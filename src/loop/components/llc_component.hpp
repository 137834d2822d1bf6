#pragma once
// The low-level controller (control::Llc or control::BaselineLlc) at 200 Hz: takes each target
// trajectory as it arrives over the MPC link, tracks it on the newest estimate, and sends the
// steering command to the steering actuator, the wheel torque requests to the motor controller
// and what it did to the observers.
#include <memory>

#include "control/low_level_controller.hpp"
#include "loop/executor.hpp"
#include "loop/link_ends.hpp"
#include "loop/messages.hpp"

namespace codrive::sim {

class LlcComponent final : public Component {
 public:
  struct Links {
    Receiver<TargetsMessage>& targets;
    Receiver<VehicleState>& estimate;
    Sender<SteeringMessage>& steering;
    Sender<TorqueMessage>& torque_request;
    Sender<LlcReport>& report;
  };
  LlcComponent(std::unique_ptr<control::LowLevelController> llc, Links links);
  void step(double t_s) override;

 private:
  std::unique_ptr<control::LowLevelController> llc_;
  Links links_;
  std::uint64_t trajectories_seen_ = 0;
  LlcReport report_;
};

}  // namespace codrive::sim
