#include "tro_options.hpp"

#include "core/yaml_strict.hpp"
#include "data_paths.hpp"
#include "report/settings_json.hpp"

namespace codrive::app {

void addTroOptions(CLI::App* sub, TroOptions& o) {
  sub->add_option("--tro-config", o.file, "TRO tuning: cost weights, initial guess, solvers (default: config/tro.yaml)");
  sub->add_option("--solver", o.solver,
                  "TRO's NLP solver: codrive's own interior-point method or Ipopt, the reference (default: the TRO "
                  "tuning's solver.name, codrive as shipped)")
      ->check(CLI::IsMember({"codrive", "ipopt"}));
}

std::string troConfigPath(const TroOptions& o) { return o.file.empty() ? dataPath("config/tro.yaml") : o.file; }

TroFile loadTroFile(const TroOptions& o) {
  const std::string path = troConfigPath(o);
  const YAML::Node doc = core::loadYamlFile(path);
  TroFile f{planning::troSettingsFrom(doc, path), report::yamlNodeJson(doc)};
  if (!o.solver.empty()) f.settings.solver = o.solver;
  return f;
}

}  // namespace codrive::app
