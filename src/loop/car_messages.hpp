#pragma once
// The messages between codrive and the car around it: the actuator commands it sends, the
// mission commands it takes (team, remote emergency system) and the mission state it reports.
// Values only, stamped with the local executor's time t_s like the loop's messages
// (messages.hpp), so each crosses a process boundary as it is (DDS: msg/codrive_msgs).
#include <array>
#include <cstdint>
#include <string>

#include "core/signals.hpp"

namespace codrive::sim {

/// Which of the actuator fields the car takes (steering in every profile).
enum class ActuatorProfile {
  kWheelTorques = 0,  ///< a torque at each wheel
  kAxleTorques = 1,   ///< a torque per axle
  kAckermann = 2,     ///< a speed and an acceleration
};
inline const char* toString(ActuatorProfile profile) {
  switch (profile) {
    case ActuatorProfile::kWheelTorques: return "wheel_torques";
    case ActuatorProfile::kAxleTorques: return "axle_torques";
    case ActuatorProfile::kAckermann: return "ackermann";
  }
  return "?";
}

/// The actuator commands (drive -> car).
struct ActuatorsMessage {
  double t_s = 0.0;              ///< time of the torque (or speed) command
  ActuatorProfile profile = ActuatorProfile::kWheelTorques;
  double steering_t_s = 0.0;     ///< time of the steering command
  double steering_rad = 0.0;     ///< requested road-wheel steering angle
  WheelArray wheel_torque_nm{};  ///< drive (+) / regenerative (-) torque at each wheel
  std::array<double, 2> axle_torque_nm{};  ///< front, rear
  double speed_mps = 0.0;        ///< requested longitudinal speed (Ackermann)
  double acceleration_mps2 = 0.0;  ///< requested longitudinal acceleration (Ackermann)
};

/// A mission command (team, remote emergency system -> drive).
enum class MissionCommand {
  kGo = 1,    ///< start the mission
  kStop = 2,  ///< the rules' emergency stop
};
inline const char* toString(MissionCommand command) {
  switch (command) {
    case MissionCommand::kGo: return "go";
    case MissionCommand::kStop: return "stop";
  }
  return "?";
}

struct MissionCommandMessage {
  double t_s = 0.0;  ///< when the command was given
  MissionCommand command = MissionCommand::kStop;
};

/// Where the mission is (drive -> all).
enum class MissionState {
  kReady = 1,      ///< waiting for go
  kDriving = 2,
  kFinished = 3,   ///< the mission is complete and the car stands
  kEmergency = 4,  ///< stopped by a stop command or the safety layer (the cause says which)
};
inline const char* toString(MissionState state) {
  switch (state) {
    case MissionState::kReady: return "ready";
    case MissionState::kDriving: return "driving";
    case MissionState::kFinished: return "finished";
    case MissionState::kEmergency: return "emergency";
  }
  return "?";
}

struct MissionStateMessage {
  double t_s = 0.0;    ///< when the state was entered or last confirmed
  MissionState state = MissionState::kReady;
  std::string cause;   ///< why the state was entered ("" when there is nothing to say)
  std::uint32_t laps = 0;  ///< laps completed
};

}  // namespace codrive::sim
