#include "planning/mpc_file.hpp"

#include "core/yaml_strict.hpp"

namespace codrive::planning {

MpcFile loadMpcFile(const std::string& path) { return mpcFileFrom(core::loadYamlFile(path), path); }

MpcFile mpcFileFrom(const YAML::Node& doc, const std::string& path) {
  MpcFile f;
  f.mpc = mpcSettingsFrom(doc, path);
  f.emergency = emergencySettingsFrom(doc, path, f.mpc.reinit_after_failures);
  f.grip = gripObserverSettingsFrom(doc, path);
  return f;
}

}  // namespace codrive::planning
