#pragma once
// Reads config/llc.yaml: sections full: (the paper's LLC), baseline: (the paper's baseline) and motor:
// (traction control). Every key is required, carries its unit and is range checked; unknown,
// duplicate or missing keys and bad numbers raise InputError naming the key and its line.
// Vehicle data (mass, geometry, limits) do not belong here: see LlcVehicle.
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/settings_table.hpp"

#include "control/baseline_llc.hpp"
#include "control/llc.hpp"
#include "control/motor_controller.hpp"

namespace codrive::control {

struct LlcConfig {
  LlcGains full;
  BaselineLlcGains baseline;
  MotorControllerParams motor;  ///< torque_max_nm and wheel_radius_m: see withVehicle()
};

/// Parses YAML text; file_name is used in error messages only.
LlcConfig parseLlcConfig(const std::string& yaml_text, const std::string& file_name);
/// Reads and parses a file (a missing file is an InputError).
LlcConfig loadLlcConfig(const std::string& path);
/// The same from the file already read (`file` names it in errors).
LlcConfig llcConfigFrom(const YAML::Node& doc, const std::string& file);
/// The keys of config/llc.yaml.
const core::SettingsTable<LlcConfig>& llcConfigTable();
/// The motor parameters completed with the vehicle's torque limit and wheel radius.
MotorControllerParams withVehicle(MotorControllerParams params, const LlcVehicle& vehicle);
/// Path of the bundled config/llc.yaml. Inline, so that it names the data of the build that
/// includes it: the source tree in the build tree, share/codrive of the installed package
/// (CODRIVE_DATA_DIR of codrive::core).
inline std::string defaultLlcConfigPath() { return std::string(CODRIVE_DATA_DIR) + "/config/llc.yaml"; }

}  // namespace codrive::control
