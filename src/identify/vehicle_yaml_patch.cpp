#include "identify/vehicle_yaml_patch.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "model/vehicle_params.hpp"

namespace codrive::identify {
namespace {

/// Refuses what the vehicle file's loader would: a key that is not a planning key
/// (model::vehicleParamsTable) or a value, as written, outside the key's range.
void checkIdentifiedValue(const std::string& key, double value, const std::string& file) {
  const core::Setting<model::VehicleParams>* k = core::findSetting(model::vehicleParamsTable(), key);
  if (!k)
    throw InputError(file, 0, "cannot write the identified value: '" + key +
                                  "' is not a key of the vehicle file's planning sections");
  const std::string written = yamlNumber(value);
  const double v = std::strtod(written.c_str(), nullptr);
  if (!k->admits(v))
    throw InputError(file, 0, "cannot write the identified value: '" + key + "' = " + written +
                                  " is outside the physical range " + k->rangeText());
}

}  // namespace

std::string yamlNumber(double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", value);
  std::string s = buf;
  // YAML reads "1e+02" fine, but keep a decimal point so the value reads as a float.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string patchVehicleYaml(const std::string& text, const std::map<std::string, double>& values,
                             const std::string& header, const std::string& file) {
  for (const auto& [path, value] : values) checkIdentifiedValue(path, value, file);
  std::vector<std::pair<int, std::string>> stack;  // (indent, key) of the enclosing maps
  std::map<std::string, bool> done;
  std::ostringstream out;
  std::istringstream head(header);
  const std::string marker = "# identify: ";
  for (std::string line; std::getline(head, line);) out << marker << line << '\n';
  std::istringstream in(text);
  bool top = true;
  for (std::string line; std::getline(in, line);) {
    if (top && line.rfind(marker, 0) == 0) continue;
    top = false;
    const std::size_t indent = line.find_first_not_of(' ');
    const std::size_t colon = line.find(':');
    const bool key_line = indent != std::string::npos && line[indent] != '#' && line[indent] != '-' &&
                          colon != std::string::npos && colon > indent &&
                          line.find_first_of(" #", indent) >= colon;
    if (!key_line) {
      out << line << '\n';
      continue;
    }
    const int level = static_cast<int>(indent);
    while (!stack.empty() && stack.back().first >= level) stack.pop_back();
    const std::string key = line.substr(indent, colon - indent);
    std::string path;
    for (const auto& s : stack) path += s.second + ".";
    path += key;
    stack.emplace_back(level, key);
    const auto it = values.find(path);
    if (it == values.end()) {
      out << line << '\n';
      continue;
    }
    // value = the text after the colon up to the comment; keep the comment's column if possible
    const std::size_t value_begin = line.find_first_not_of(' ', colon + 1);
    const std::size_t comment = line.find('#', colon + 1);
    const std::string value = yamlNumber(it->second);
    std::string rebuilt = line.substr(0, colon + 1) + " " + value;
    if (comment != std::string::npos && value_begin != comment) {
      const std::size_t pad = rebuilt.size() < comment ? comment - rebuilt.size() : 1;
      rebuilt += std::string(pad, ' ') + line.substr(comment);
    }
    out << rebuilt << '\n';
    done[path] = true;
  }
  for (const auto& [path, value] : values)
    if (!done.count(path)) throw InputError(file, 0, "cannot write the identified value: no key '" + path + "'");
  return out.str();
}

}  // namespace codrive::identify
