#include "study/study_config.hpp"

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "core/yaml_strict.hpp"

namespace codrive::study {

namespace {
struct Bounds {
  const char* name;
  double lo, hi;  ///< what the loader accepts for min and max
};
// Wide physical sanity bounds, in the order of the draws; the study's ranges themselves live
// in study.yaml (their reasons there and in docs/study.md).
const Bounds kBounds[] = {
    {"mass_rel_1", -0.5, 0.5},           {"yaw_inertia_rel_1", -0.5, 0.5},
    {"peak_friction_rel_1", -0.5, 0.5},  {"load_sensitivity_1", -1.0, 0.0},
    {"cog_shift_m", -0.3, 0.3},          {"lift_rel_1", -0.9, 1.0},
    {"steering_dead_time_s", 0.0, 0.2},  {"sensor_latency_s", 0.0, 0.2},
    {"sensor_unstamped_latency_s", 0.0, 0.2},
    // the stack's map as a mapping run makes it (optional in study.yaml: 0 without)
    {"map_noise_m", 0.0, 1.0},           {"map_missing_share_1", 0.0, 0.5},
    {"map_duplicate_share_1", 0.0, 1.0}, {"map_colour_errors", 0.0, 20.0},
    // tyre shape and transient
    {"tyre_b_rel_1", -0.5, 0.5},         {"tyre_c_rel_1", -0.25, 0.25},
    {"tyre_e_shift_1", -1.0, 1.0},       {"relaxation_length_long_rel_1", -0.8, 2.0},
    {"relaxation_length_lat_rel_1", -0.8, 2.0},
    // actuators and latencies
    {"steering_rate_rel_1", -0.8, 1.0},  {"steering_bandwidth_rel_1", -0.8, 1.0},
    {"torque_bus_latency_s", 0.0, 0.1},  {"motor_time_constant_rel_1", -0.9, 5.0},
    {"mpc_computation_time_s", 0.0, 0.1},
    // the estimator
    {"sensor_noise_scale_1", 0.0, 10.0}, {"yaw_rate_bias_radps", -0.1, 0.1},
    {"vy_bias_mps", -1.0, 1.0},          {"ax_bias_mps2", -2.0, 2.0},
    // aero and the accumulator
    {"aero_balance_shift_1", -0.3, 0.3}, {"drag_rel_1", -0.5, 0.5},
    {"charge_power_rel_1", -0.9, 1.0},
};
bool optionalRange(const std::string& name) { return name.rfind("map_", 0) == 0; }

/// A whole, non-negative seed bound of tuning_seeds.
std::uint64_t seedBound(core::YamlSection& s, const std::string& key, const std::string& path) {
  const double v = s.number(key, 0.0, 9007199254740992.0);  // 2^53: exact as a double
  if (v != std::floor(v))
    throw InputError(path, s.lineOf(key), "'tuning_seeds." + key + "' must be a whole number");
  return static_cast<std::uint64_t>(v);
}
}  // namespace

const std::vector<std::string>& rangeNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Bounds& b : kBounds) v.emplace_back(b.name);
    return v;
  }();
  return names;
}

bool StudyConfig::perturbsMap() const {
  for (const Range& r : ranges)
    if (r.name.rfind("map_", 0) == 0 && r.max > 0.0) return true;
  return false;
}

const Range& StudyConfig::range(const std::string& name) const {
  for (const Range& r : ranges)
    if (r.name == name) return r;
  throw std::logic_error("no study range '" + name + "'");
}

std::vector<Range> StudyConfig::varyingRanges() const {
  std::vector<Range> v;
  for (const std::string& name : rangeNames())
    if (range(name).varies()) v.push_back(range(name));
  return v;
}

std::string StudyConfig::seedPurpose(std::uint64_t seed) const {
  return seed >= tuning_seed_min && seed <= tuning_seed_max ? "tuning" : "reporting";
}

StudyConfig loadStudyConfig(const std::string& path) { return studyConfigFrom(core::loadYamlFile(path), path); }

StudyConfig studyConfigFrom(const YAML::Node& doc, const std::string& path) {
  core::YamlSection root(doc, path, "");
  StudyConfig c;
  {
    auto p = root.section("perturbation");
    for (const Bounds& b : kBounds) {
      Range r;
      r.name = b.name;
      if (optionalRange(b.name) && !p.has(b.name)) {
        c.ranges.push_back(r);
        continue;
      }
      auto s = p.section(b.name);
      r.min = s.number("min", b.lo, b.hi);
      r.max = s.number("max", b.lo, b.hi);
      if (r.min > r.max)
        throw InputError(path, s.lineOf("max"),
                         "'perturbation." + r.name + "': max (" + std::to_string(r.max) + ") is below min (" +
                             std::to_string(r.min) + ")");
      s.finish();
      c.ranges.push_back(r);
    }
    p.finish();
  }
  c.mpc_computation_delay = root.text("mpc_computation_delay");
  if (c.mpc_computation_delay != "fixed" && c.mpc_computation_delay != "off")
    throw InputError(path, root.lineOf("mpc_computation_delay"),
                     "'mpc_computation_delay' must be fixed or off, not '" + c.mpc_computation_delay + "'");
  {
    auto s = root.section("tuning_seeds");
    c.tuning_seed_min = seedBound(s, "min", path);
    c.tuning_seed_max = seedBound(s, "max", path);
    if (c.tuning_seed_min > c.tuning_seed_max)
      throw InputError(path, s.lineOf("max"), "'tuning_seeds': max is below min");
    s.finish();
  }
  root.finish();
  return c;
}

}  // namespace codrive::study
