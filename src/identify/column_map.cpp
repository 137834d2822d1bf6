#include "identify/column_map.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/yaml_strict.hpp"

namespace codrive::identify {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The units each kind of signal may be logged in, with their factor to codrive's unit.
const std::map<std::string, std::map<std::string, double>>& unitsByKind() {
  static const std::map<std::string, std::map<std::string, double>> units = {
      {"time", {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"ns", 1e-9}}},
      {"speed", {{"m/s", 1.0}, {"km/h", 1.0 / 3.6}}},
      {"rate", {{"rad/s", 1.0}, {"deg/s", kPi / 180.0}}},
      {"acceleration", {{"m/s^2", 1.0}, {"g", 9.80665}}},
      {"angle", {{"rad", 1.0}, {"deg", kPi / 180.0}}},
      {"torque", {{"N m", 1.0}, {"Nm", 1.0}}},
      {"force", {{"N", 1.0}, {"kN", 1e3}}},
  };
  return units;
}

const std::map<std::string, std::string>& kindOf() {
  static const std::map<std::string, std::string> kinds = {
      {"t_s", "time"},          {"t_est_s", "time"},      {"vx_mps", "speed"},       {"vy_mps", "speed"},
      {"r_radps", "rate"},      {"ax_mps2", "acceleration"}, {"ay_mps2", "acceleration"}, {"delta_rad", "angle"},
      {"torque_fl_nm", "torque"}, {"torque_fr_nm", "torque"}, {"torque_rl_nm", "torque"}, {"torque_rr_nm", "torque"},
      {"fm_n", "force"},        {"mtv_nm", "torque"},
  };
  return kinds;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

const std::vector<std::string> kSignals = {"t_s",          "t_est_s",      "vx_mps",       "vy_mps",      "r_radps",
                                           "ax_mps2",      "ay_mps2",      "delta_rad",    "torque_fl_nm", "torque_fr_nm",
                                           "torque_rl_nm", "torque_rr_nm", "fm_n",         "mtv_nm"};

ColumnSource ColumnMap::source(const std::string& signal) const {
  const auto it = signals.find(signal);
  return it != signals.end() ? it->second : ColumnSource{signal, 1.0};
}

ColumnMap readColumnMap(const std::string& path) {
  const YAML::Node root = core::loadYamlFile(path);
  ColumnMap map;
  map.file = path;
  const auto line = [](const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; };
  if (!root.IsMap()) throw InputError(path, line(root), "a column map is a YAML map with a 'columns' section");
  for (const auto& top : root) {
    const std::string key = top.first.as<std::string>();
    if (key == "columns") continue;
    if (key == "time_restarts") {
      const std::string v = top.second.IsScalar() ? top.second.as<std::string>() : "";
      if (v != "split" && v != "error")
        throw InputError(path, line(top.second), "time_restarts must be 'split' or 'error', not '" + v + "'");
      map.split_time_restarts = v == "split";
      continue;
    }
    throw InputError(path, line(top.first), "unknown key '" + key + "' (known: columns, time_restarts)");
  }
  const YAML::Node columns = root["columns"];
  if (!columns || !columns.IsMap())
    throw InputError(path, line(root), "missing section 'columns' (codrive signal: the log's column)");
  for (const auto& entry : columns) {
    const std::string signal = entry.first.as<std::string>();
    const int at = line(entry.first);
    const auto kind = kindOf().find(signal);
    if (kind == kindOf().end())
      throw InputError(path, at, "unknown signal '" + signal + "' (known: " + joined(kSignals) + ")");
    ColumnSource src;
    std::string unit;
    double sign = 1.0;
    if (entry.second.IsScalar()) {
      src.column = entry.second.as<std::string>();
    } else if (entry.second.IsMap()) {
      for (const auto& field : entry.second) {
        const std::string f = field.first.as<std::string>();
        if (f == "column") {
          src.column = field.second.as<std::string>();
        } else if (f == "unit") {
          unit = field.second.as<std::string>();
        } else if (f == "sign") {
          const std::string v = field.second.as<std::string>();
          if (v != "1" && v != "+1" && v != "-1")
            throw InputError(path, line(field.second), signal + ": sign must be 1 or -1, not '" + v + "'");
          sign = v == "-1" ? -1.0 : 1.0;
        } else {
          throw InputError(path, line(field.first), signal + ": unknown field '" + f + "' (known: column, unit, sign)");
        }
      }
    } else {
      throw InputError(path, at, signal + ": give the column's name, or {column: NAME, unit: UNIT, sign: -1}");
    }
    if (src.column.empty()) throw InputError(path, at, signal + ": no column named");
    if (src.column.rfind("true_", 0) == 0)
      throw InputError(path, at, signal + " mapped to '" + src.column +
                                     "': a true_ column is the simulator's truth, identification reads only what the "
                                     "car measured");
    double factor = 1.0;
    if (!unit.empty()) {
      const std::map<std::string, double>& units = unitsByKind().at(kind->second);
      const auto u = units.find(unit);
      if (u == units.end()) {
        std::vector<std::string> names;
        for (const auto& [name, value] : units) names.push_back(name);
        throw InputError(path, at, signal + ": unit '" + unit + "' is not a " + kind->second + " unit (known: " +
                                       joined(names) + ")");
      }
      factor = u->second;
    }
    src.scale = sign * factor;
    map.signals[signal] = src;
  }
  return map;
}

}  // namespace codrive::identify
