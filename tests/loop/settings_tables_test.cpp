// Every shipped settings file read through its tables: each key of the tables is in the file,
// and the echo of what was loaded gives back the file's value at the same key.
#include <gtest/gtest.h>

#include <string>

#include "control/llc_config.hpp"
#include "core/settings_table.hpp"
#include "core/yaml_strict.hpp"
#include "loop/scoring.hpp"
#include "planning/mpc_file.hpp"
#include "planning/tro_settings.hpp"
#include "support/settings_table_checks.hpp"

namespace codrive {
namespace {

const std::string kRoot = CODRIVE_DATA_DIR;

/// The echo's value at a dotted key.
const nlohmann::json& at(const nlohmann::json& echo, const std::string& key) {
  const auto [path, name] = core::splitKey(key);
  const nlohmann::json* j = &echo;
  for (const std::string& part : path) j = &j->at(part);
  return j->at(name);
}

template <class S>
void expectEchoIsFile(const core::SettingsTable<S>& table, const S& loaded, const std::string& file) {
  const YAML::Node doc = core::loadYamlFile(kRoot + "/" + file);
  const nlohmann::json echo = core::settingsJson(table, loaded);
  for (const core::Setting<S>& k : table) {
    const YAML::Node v = testing::valueAt(doc, k.key);
    ASSERT_TRUE(v.IsDefined()) << file << ": " << k.key;
    const nlohmann::json& e = at(echo, k.key);
    switch (k.kind) {
      case core::SettingKind::kNumber: EXPECT_EQ(e.get<double>(), v.as<double>()) << file << ": " << k.key; break;
      case core::SettingKind::kInteger: EXPECT_EQ(e.get<int>(), v.as<int>()) << file << ": " << k.key; break;
      case core::SettingKind::kFlag: EXPECT_EQ(e.get<bool>(), v.as<bool>()) << file << ": " << k.key; break;
      case core::SettingKind::kText:
        EXPECT_EQ(e.get<std::string>(), v.as<std::string>()) << file << ": " << k.key;
        break;
    }
  }
}

TEST(SettingsTables, TheMpcFileEchoesAsWritten) {
  const planning::MpcFile f = planning::loadMpcFile(kRoot + "/config/mpc.yaml");
  expectEchoIsFile(planning::mpcSettingsTable(), f.mpc, "config/mpc.yaml");
  expectEchoIsFile(planning::emergencySettingsTable(), f.emergency, "config/mpc.yaml");
  expectEchoIsFile(planning::gripObserverSettingsTable(), f.grip, "config/mpc.yaml");
}

TEST(SettingsTables, TheTroFileEchoesAsWritten) {
  expectEchoIsFile(planning::troSettingsTable(), planning::loadTroSettings(kRoot + "/config/tro.yaml"),
                   "config/tro.yaml");
}

TEST(SettingsTables, TheLlcFileEchoesAsWritten) {
  expectEchoIsFile(control::llcConfigTable(), control::loadLlcConfig(kRoot + "/config/llc.yaml"), "config/llc.yaml");
}

TEST(SettingsTables, TheScoringFileEchoesAsWritten) {
  expectEchoIsFile(sim::scoringSettingsTable(), sim::loadScoringSettings(kRoot + "/config/scoring.yaml"),
                   "config/scoring.yaml");
}

}  // namespace
}  // namespace codrive
