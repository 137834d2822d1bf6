#include "loop/scoring.hpp"

#include "core/yaml_strict.hpp"

namespace codrive::sim {

ScoringSettings loadScoringSettings(const std::string& path) {
  return scoringSettingsFrom(core::loadYamlFile(path), path);
}

ScoringSettings scoringSettingsFrom(const YAML::Node& doc, const std::string& path) {
  core::YamlSection root(doc, path, "");
  auto s = root.section("scoring");
  ScoringSettings out;
  out.rules = s.text("rules");
  out.cone_down_or_out_s = s.number("cone_down_or_out_s", 0.0, 1000.0);
  out.off_course_s = s.number("off_course_s", 0.0, 1000.0);
  s.finish();
  root.finish();
  return out;
}

}  // namespace codrive::sim
