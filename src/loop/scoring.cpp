#include "loop/scoring.hpp"

#include "core/yaml_strict.hpp"

namespace codrive::sim {

ScoringSettings loadScoringSettings(const std::string& path) {
  return scoringSettingsFrom(core::loadYamlFile(path), path);
}

const core::SettingsTable<ScoringSettings>& scoringSettingsTable() {
  using S = ScoringSettings;
  static const core::SettingsTable<S> table = {
      {"scoring.rules", [](S& s) -> auto& { return s.rules; }},
      {"scoring.cone_down_or_out_s", "s", 0.0, 1000.0, [](S& s) -> auto& { return s.cone_down_or_out_s; }},
      {"scoring.off_course_s", "s", 0.0, 1000.0, [](S& s) -> auto& { return s.off_course_s; }},
  };
  return table;
}

ScoringSettings scoringSettingsFrom(const YAML::Node& doc, const std::string& path) {
  core::YamlSection root(doc, path, "");
  ScoringSettings out;
  core::loadSettings(scoringSettingsTable(), root, out);
  root.finish();
  return out;
}

}  // namespace codrive::sim
