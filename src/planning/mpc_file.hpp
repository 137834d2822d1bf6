#pragma once
// The MPC settings file (config/mpc.yaml) read once: MPC-Curv's tuning, the safety layer's
// (emergency:) and the grip observers' (grip_observer:).
#include <string>

#include "planning/emergency_settings.hpp"
#include "planning/grip_observer.hpp"
#include "planning/mpc_settings.hpp"

namespace codrive::planning {

struct MpcFile {
  MpcSettings mpc;
  EmergencySettings emergency;
  GripCorrectionSettings grip;
};

/// Bad input -> InputError naming the file, line and key.
MpcFile loadMpcFile(const std::string& path);
/// The same from the file already read (`path` names it in errors).
MpcFile mpcFileFrom(const YAML::Node& doc, const std::string& path);

}  // namespace codrive::planning
