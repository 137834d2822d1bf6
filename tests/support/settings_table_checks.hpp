#pragma once
// What the tests of a settings table check a file and its echo with: the file's value at a
// dotted key, the echo's number of values, the row of a key, a value just outside its range.
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "core/settings_table.hpp"

namespace codrive::testing {

/// The value at `key`'s dotted path (const lookups: they never add a key to `node`).
inline YAML::Node valueAt(const YAML::Node& node, const std::string& key) {
  const std::size_t dot = key.find('.');
  if (dot == std::string::npos) return node[key];
  return valueAt(node[key.substr(0, dot)], key.substr(dot + 1));
}

/// The values of a nested echo (its leaves).
inline int leafCount(const nlohmann::json& j) {
  if (!j.is_object()) return 1;
  int n = 0;
  for (const auto& item : j.items()) n += leafCount(item.value());
  return n;
}

/// The row of `key` (std::out_of_range when the table has none).
template <class S>
const core::Setting<S>& settingOf(const core::SettingsTable<S>& table, const std::string& key) {
  if (const core::Setting<S>* k = core::findSetting(table, key)) return *k;
  throw std::out_of_range(key);
}

/// The nearest value past the key's bound that reads back as itself: the next whole number, the
/// next double (1e-9 past a zero bound).
template <class S>
std::string justOutside(const core::Setting<S>& k, bool above) {
  if (k.kind == core::SettingKind::kInteger) return std::to_string(static_cast<int>(above ? k.hi + 1 : k.lo - 1));
  const double bound = above ? k.hi : k.lo;
  const double v = bound == 0.0 ? (above ? 1e-9 : -1e-9) : std::nextafter(bound, above ? HUGE_VAL : -HUGE_VAL);
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

}  // namespace codrive::testing
