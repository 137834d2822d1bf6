#pragma once
// A settings struct's one table: each key of its file with its unit, range and kind, and the
// member it fills. The table is the only place a key is spelled: it drives loading (strict, as
// YamlSection: every key once, known, finite, in range, whole numbers whole), the echo of the
// values in effect (summary.json, tro.json) and the key lists that the fuzz dictionaries and
// the identify patch are checked against. A key is a dotted path of the file's sections
// ("horizon.stages_1"); the table lists keys in the file's order.
//
//   const SettingsTable<MpcSettings> table = {
//       {"horizon.stages_1", "1", 2, 400, [](MpcSettings& s) -> auto& { return s.horizon; }},
//       {"solver.qp_warm_start", [](MpcSettings& s) -> auto& { return s.sqp.qp.warm_start; }},
//   };
#include <algorithm>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/yaml_strict.hpp"

namespace codrive::core {

enum class SettingKind { kNumber, kInteger, kFlag, kText };

/// A number's range: [lo, hi], or (lo, hi] for a quantity that must exceed lo (a gain, a time constant).
enum class LowerBound { kInclusive, kExclusive };

template <class S>
struct Setting {
  using NumberRef = double& (*)(S&);
  using IntegerRef = int& (*)(S&);
  using FlagRef = bool& (*)(S&);
  using TextRef = std::string& (*)(S&);

  /// A number or a whole number (kind from the member's type: double or int) in [lo, hi].
  template <class Ref>
  Setting(std::string key_, std::string unit_, double lo_, double hi_, Ref ref)
      : key(std::move(key_)), unit(std::move(unit_)), lo(lo_), hi(hi_) {
    bind(+ref);
  }
  /// A number in (lo, hi] with LowerBound::kExclusive.
  template <class Ref>
  Setting(std::string key_, std::string unit_, double lo_, double hi_, LowerBound lower_, Ref ref)
      : key(std::move(key_)), unit(std::move(unit_)), lo(lo_), hi(hi_), lower(lower_) {
    bind(+ref);
  }
  /// A flag (bool member) or a text (std::string member).
  template <class Ref>
  Setting(std::string key_, Ref ref) : key(std::move(key_)) {
    bind(+ref);
  }

  bool aboveLo() const { return lower == LowerBound::kExclusive; }
  /// Whether a number lies in this key's range, and the range as text ("[lo, hi]", "(lo, hi]").
  bool admits(double v) const { return inPhysicalRange(v, lo, hi, aboveLo()); }
  std::string rangeText() const { return physicalRangeText(lo, hi, aboveLo()); }

  std::string key;   ///< dotted path in the file
  std::string unit;  ///< SI unit ("1": dimensionless); empty for flags and texts
  double lo = 0.0, hi = 0.0;
  LowerBound lower = LowerBound::kInclusive;
  SettingKind kind = SettingKind::kNumber;
  NumberRef number = nullptr;
  IntegerRef integer = nullptr;
  FlagRef flag = nullptr;
  TextRef text = nullptr;

 private:
  void bind(NumberRef r) { kind = SettingKind::kNumber, number = r; }
  void bind(IntegerRef r) { kind = SettingKind::kInteger, integer = r; }
  void bind(FlagRef r) { kind = SettingKind::kFlag, flag = r; }
  void bind(TextRef r) { kind = SettingKind::kText, text = r; }
};

template <class S>
using SettingsTable = std::vector<Setting<S>>;

/// The key's sections and its name: "a.b.c" -> {"a", "b"}, "c".
std::pair<std::vector<std::string>, std::string> splitKey(const std::string& key);

/// Reads one setting from its section (already navigated to).
template <class S>
void readSetting(const Setting<S>& k, const std::string& name, YamlSection& section, S& s) {
  switch (k.kind) {
    case SettingKind::kNumber:
      k.number(s) = k.aboveLo() ? section.numberAbove(name, k.lo, k.hi) : section.number(name, k.lo, k.hi);
      break;
    case SettingKind::kInteger:
      k.integer(s) = section.integer(name, static_cast<int>(k.lo), static_cast<int>(k.hi));
      break;
    case SettingKind::kFlag:
      k.flag(s) = section.flag(name);
      break;
    case SettingKind::kText:
      k.text(s) = section.text(name);
      break;
  }
}

/// Reads the keys of the section at `path` and, recursively, its subsections (each finished:
/// no other key in it).
template <class S>
void loadSection(const SettingsTable<S>& table, const std::vector<std::string>& path, YamlSection& section, S& s) {
  std::vector<std::string> children;  // in the order the table first names them
  for (const Setting<S>& k : table) {
    const auto [p, name] = splitKey(k.key);
    if (p.size() < path.size() || !std::equal(path.begin(), path.end(), p.begin())) continue;
    if (p.size() == path.size())
      readSetting(k, name, section, s);
    else if (std::find(children.begin(), children.end(), p[path.size()]) == children.end())
      children.push_back(p[path.size()]);
  }
  for (const std::string& c : children) {
    YamlSection child = section.section(c);
    std::vector<std::string> deeper = path;
    deeper.push_back(c);
    loadSection(table, deeper, child, s);
    child.finish();
  }
}

/// Fills `s` from `root`: every key of the table required, each section the table names holding
/// no other key. `root` itself is left to the caller to finish (a file may hold sections another
/// table reads).
template <class S>
void loadSettings(const SettingsTable<S>& table, YamlSection& root, S& s) {
  loadSection(table, {}, root, s);
}

/// The values in effect, nested as the file's sections.
template <class S>
nlohmann::json settingsJson(const SettingsTable<S>& table, const S& values) {
  S& s = const_cast<S&>(values);  // the references are read only here
  nlohmann::json out = nlohmann::json::object();
  for (const Setting<S>& k : table) {
    const auto [path, name] = splitKey(k.key);
    nlohmann::json* at = &out;
    for (const std::string& part : path) at = &(*at)[part];
    switch (k.kind) {
      case SettingKind::kNumber: (*at)[name] = k.number(s); break;
      case SettingKind::kInteger: (*at)[name] = k.integer(s); break;
      case SettingKind::kFlag: (*at)[name] = k.flag(s); break;
      case SettingKind::kText: (*at)[name] = k.text(s); break;
    }
  }
  return out;
}

/// The row of `key` (nullptr: not a key of the table).
template <class S>
const Setting<S>* findSetting(const SettingsTable<S>& table, const std::string& key) {
  const auto it = std::find_if(table.begin(), table.end(), [&key](const Setting<S>& k) { return k.key == key; });
  return it == table.end() ? nullptr : &*it;
}

/// Marks the top-level sections the table's keys name as read elsewhere (a file that several
/// tables share, e.g. the MPC file's three).
template <class S>
void skipSectionsOf(const SettingsTable<S>& table, YamlSection& root) {
  for (const Setting<S>& k : table) {
    const auto path = splitKey(k.key).first;
    if (!path.empty()) root.skip(path.front());
  }
}

/// The table's keys (dotted), in order.
template <class S>
std::vector<std::string> settingKeys(const SettingsTable<S>& table) {
  std::vector<std::string> keys;
  for (const Setting<S>& k : table) keys.push_back(k.key);
  return keys;
}

}  // namespace codrive::core
