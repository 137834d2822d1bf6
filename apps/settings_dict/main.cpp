// codrive_settings_dict TARGET: the words of a YAML reader's settings tables (every section and
// key name), one quoted word per line, as a libFuzzer dictionary. scripts/fuzz.sh joins them to
// fuzz/dict/yaml_syntax.dict, so the fuzzer's words follow the tables, which spell every key once.
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "control/llc_config.hpp"
#include "core/settings_table.hpp"
#include "model/vehicle_params.hpp"
#include "planning/mpc_settings.hpp"
#include "planning/emergency_settings.hpp"
#include "planning/grip_observer.hpp"
#include "planning/tro_settings.hpp"
#include "sim/car/car_params.hpp"

namespace {

using namespace codrive;

template <class S>
void addWords(const core::SettingsTable<S>& table, std::set<std::string>& words) {
  for (const std::string& key : core::settingKeys(table)) {
    auto [path, name] = core::splitKey(key);
    words.insert(path.begin(), path.end());
    words.insert(name);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string target = argc == 2 ? argv[1] : "";
  std::set<std::string> words;
  if (target == "mpc_yaml") {
    addWords(planning::mpcSettingsTable(), words);
    addWords(planning::emergencySettingsTable(), words);
    addWords(planning::gripObserverSettingsTable(), words);
  } else if (target == "tro_yaml") {
    addWords(planning::troSettingsTable(), words);
  } else if (target == "llc_yaml") {
    addWords(control::llcConfigTable(), words);
  } else if (target == "vehicle_yaml") {
    addWords(model::vehicleParamsTable(), words);
    addWords(sim::carParamsTable(), words);
  } else {
    std::fprintf(stderr, "usage: codrive_settings_dict mpc_yaml|tro_yaml|llc_yaml|vehicle_yaml\n");
    return 2;
  }
  std::printf("# the keys of %s's settings tables (codrive_settings_dict)\n", target.c_str());
  for (const std::string& w : words) std::printf("\"%s\"\n", w.c_str());
  return 0;
}
