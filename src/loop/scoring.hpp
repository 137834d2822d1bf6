#pragma once
// Scoring a lap as the rules do: the raw time plus a penalty per cone the car knocks down or
// out and per off-course (config/scoring.yaml, `scoring:`).
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/settings_table.hpp"

namespace codrive::sim {

struct ScoringSettings {
  std::string rules = "Formula Student Rules 2024, trackdrive";  ///< where the values come from
  double cone_down_or_out_s = 2.0;  ///< per cone the body touches
  double off_course_s = 10.0;       ///< per time all four wheels leave the track
};

/// Reads the `scoring:` section (strict: unknown, duplicate or out-of-range keys -> InputError
/// naming file and line).
ScoringSettings loadScoringSettings(const std::string& path);
/// The same from the file already read (`path` names it in errors).
ScoringSettings scoringSettingsFrom(const YAML::Node& doc, const std::string& path);
/// The keys of config/scoring.yaml.
const core::SettingsTable<ScoringSettings>& scoringSettingsTable();

}  // namespace codrive::sim
