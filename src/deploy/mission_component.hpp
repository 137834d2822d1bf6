#pragma once
// The mission as the Formula Student rules run it, on the car's computer beside the safety layer
// (stepped before it on the same thread): driving from the go on, it counts the laps from the
// plans' arc length on the stack's own track. When the laps are done the car drives on until a
// stop can follow the track (SafetyComponent::stopFitsAhead: not into a corner at speed), then
// asks the safety layer for its stop; the emergency stop asks for it at once; a take-over of the
// safety layer's own is an emergency. It is done once the car has stood for a second after a
// stop, and publishes its state on every change and once a second.
#include <cstdint>
#include <string>

#include "loop/car_messages.hpp"
#include "loop/components/safety_component.hpp"
#include "loop/executor.hpp"
#include "loop/link_ends.hpp"

namespace codrive::deploy {

class MissionComponent final : public sim::Component {
 public:
  struct Links {
    sim::Receiver<sim::MissionCommandMessage>& commands;
    sim::Receiver<sim::PlanMessage>& plan;
    sim::Receiver<VehicleState>& estimate;
    sim::Sender<sim::MissionStateMessage>& state;
  };
  /// laps: the mission's laps (0: drive until stopped); track_length_m: of the stack's track.
  MissionComponent(int laps, double track_length_m, sim::SafetyComponent& safety, Links links);
  void step(double t_s) override;

  sim::MissionState state() const { return message_.state; }
  bool done() const { return done_; }
  int laps() const { return static_cast<int>(message_.laps); }
  const std::string& cause() const { return message_.cause; }

 private:
  void publish(double t_s);
  /// After the laps: the stop, once it can follow the track.
  void finish();

  int laps_wanted_;
  double track_length_m_;
  sim::SafetyComponent& safety_;
  Links links_;
  sim::MissionStateMessage message_;
  std::uint64_t commands_seen_ = 0, plans_seen_ = 0;
  double last_s_m_ = 0.0, travelled_m_ = 0.0, stood_since_s_ = -1.0, last_publish_s_ = -1e9;
  bool have_s_ = false, done_ = false;
};

}  // namespace codrive::deploy
