#pragma once
// The messages between the car's computer and the car, and of the mission (go, emergency stop,
// its state), beyond the closed loop's own (messages.hpp). Values only, each with the time it
// was produced (t_s, the sender's clock), so each crosses a process boundary as it is.
#include <array>
#include <cstdint>
#include <string>

#include "core/signals.hpp"

namespace codrive::sim {

/// How a car takes its commands: per-wheel torques and steering (the paper's car), axle torques
/// and steering (the FS-AI ADS-DV: no torque vectoring), or speed and steering (a car with its
/// own low-level control).
enum class ActuatorProfile { kWheelTorques = 0, kAxleTorques = 1, kAckermann = 2 };

struct ActuatorsMessage {
  double t_s = 0.0;  ///< the torque (or speed) command's time
  ActuatorProfile profile = ActuatorProfile::kWheelTorques;
  double steering_t_s = 0.0;  ///< the steering command's time
  double steering_rad = 0.0;
  WheelArray wheel_torque_nm{};
  std::array<double, 2> axle_torque_nm{};  ///< front, rear
  double speed_mps = 0.0;
  double acceleration_mps2 = 0.0;
};

enum class MissionCommand { kGo = 1, kStop = 2 };

struct MissionCommandMessage {
  double t_s = 0.0;
  MissionCommand command = MissionCommand::kGo;
};

enum class MissionState { kReady = 1, kDriving = 2, kFinished = 3, kEmergency = 4 };

struct MissionStateMessage {
  double t_s = 0.0;
  MissionState state = MissionState::kReady;
  std::string cause;  ///< why it is finished or in emergency ("" otherwise)
  std::uint32_t laps = 0;
};

inline const char* toString(ActuatorProfile p) {
  switch (p) {
    case ActuatorProfile::kWheelTorques: return "wheel_torques";
    case ActuatorProfile::kAxleTorques: return "axle_torques";
    case ActuatorProfile::kAckermann: return "ackermann";
  }
  return "?";
}
inline const char* toString(MissionCommand c) { return c == MissionCommand::kGo ? "go" : "stop"; }
inline const char* toString(MissionState s) {
  switch (s) {
    case MissionState::kReady: return "ready";
    case MissionState::kDriving: return "driving";
    case MissionState::kFinished: return "finished";
    case MissionState::kEmergency: return "emergency";
  }
  return "?";
}

}  // namespace codrive::sim
