#include "control/llc_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <vector>

#include "core/error.hpp"
#include "core/yaml_strict.hpp"

namespace codrive::control {
namespace {

/// One numeric key: where it goes and its allowed range (lo exclusive unless lo_inclusive).
struct NumberKey {
  const char* name;
  double* target;
  double lo;
  bool lo_inclusive;
  double hi;
};

struct BoolKey {
  const char* name;
  bool* target;
};

int lineOf(const YAML::Node& node) { return node.Mark().line + 1; }

std::string rangeText(const NumberKey& k) {
  std::ostringstream s;
  s << (k.lo_inclusive ? "[" : "(") << k.lo << ", " << k.hi << "]";
  return s.str();
}

class SectionReader {
 public:
  SectionReader(const std::string& file, const std::string& section) : file_(file), section_(section) {}

  void read(const YAML::Node& map, int section_line, const std::vector<NumberKey>& numbers,
            const std::vector<BoolKey>& bools) const {
    if (!map.IsMap()) throw InputError(file_, section_line, section_ + ": expected a map of keys");
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const int line = lineOf(it->first);
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : "";
      const std::string where = section_ + "." + key;
      if (!seen.insert(key).second) throw InputError(file_, line, "duplicate key " + where);
      bool known = false;
      for (const NumberKey& k : numbers) {
        if (key != k.name) continue;
        known = true;
        *k.target = number(it->second, where, line, k);
      }
      for (const BoolKey& k : bools) {
        if (key != k.name) continue;
        known = true;
        *k.target = boolean(it->second, where, line);
      }
      if (!known) throw InputError(file_, line, "unknown key " + where);
    }
    for (const NumberKey& k : numbers) {
      if (!seen.count(k.name)) {
        throw InputError(file_, section_line, "missing key " + section_ + "." + k.name);
      }
    }
    for (const BoolKey& k : bools) {
      if (!seen.count(k.name)) {
        throw InputError(file_, section_line, "missing key " + section_ + "." + k.name);
      }
    }
  }

 private:
  double number(const YAML::Node& value, const std::string& where, int line,
                const NumberKey& k) const {
    double v = 0.0;
    if (!value.IsScalar()) throw InputError(file_, line, where + ": expected a number");
    try {
      v = value.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(file_, line, where + ": not a number: '" + value.Scalar() + "'");
    }
    const bool above = k.lo_inclusive ? v >= k.lo : v > k.lo;
    if (!std::isfinite(v) || !above || v > k.hi) {
      throw InputError(file_, line, where + " = " + value.Scalar() + " outside " + rangeText(k));
    }
    return v;
  }

  bool boolean(const YAML::Node& value, const std::string& where, int line) const {
    if (value.IsScalar()) {
      const std::string& s = value.Scalar();
      if (s == "true") return true;
      if (s == "false") return false;
    }
    throw InputError(file_, line, where + ": expected true or false");
  }

  std::string file_;
  std::string section_;
};

}  // namespace

LlcConfig parseLlcConfig(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, "YAML syntax: " + e.msg);
  }
  return llcConfigFrom(root, file);
}

LlcConfig llcConfigFrom(const YAML::Node& root, const std::string& file) {
  if (!root.IsMap()) throw InputError(file, 0, "expected sections full:, baseline:, motor:");

  LlcConfig c;
  LlcGains& f = c.full;
  BaselineLlcGains& b = c.baseline;
  MotorControllerParams& m = c.motor;
  constexpr bool kInclusive = true;
  constexpr bool kExclusive = false;
  const std::vector<NumberKey> full_keys = {
      {"delay_shift_s", &f.sampler.delay_shift_s, 0.0, kInclusive, 0.5},
      {"steering_lag_reference_s", &f.steering_lag.configured_s, 0.0, kInclusive, 0.5},
      {"estimate_age_reference_s", &f.estimate_age_reference_s, 0.0, kInclusive, 0.5},
      {"steering_lag_min_s", &f.steering_lag.min_s, 0.0, kInclusive, 0.5},
      {"steering_lag_max_s", &f.steering_lag.max_s, 0.0, kExclusive, 0.5},
      {"steering_lag_step_s", &f.steering_lag.step_s, 0.0, kExclusive, 0.1},
      {"steering_lag_memory_s", &f.steering_lag.forgetting_time_s, 0.0, kExclusive, 100.0},
      {"steering_lag_min_contrast_1", &f.steering_lag.min_contrast_1, 0.0, kInclusive, 100.0},
      {"steering_lag_min_spread_rad", &f.steering_lag.min_spread_rad, 0.0, kInclusive, 1.0},
      {"fallback_decel_mps2", &f.sampler.fallback_decel_mps2, 0.0, kExclusive, 30.0},
      {"fallback_stop_speed_mps", &f.sampler.fallback_stop_speed_mps, 0.0, kExclusive, 10.0},
      {"yaw_kp_nm_per_radps", &f.yaw.kp_nm_per_radps, 0.0, kExclusive, 1e5},
      {"yaw_reference_delay_s", &f.yaw_schedule.reference_delay_s, 0.0, kExclusive, 1.0},
      {"yaw_actuation_delay_s", &f.yaw_schedule.actuation_delay_s, 0.0, kExclusive, 1.0},
      {"yaw_full_gain_below_mps", &f.yaw_schedule.full_gain_below_mps, 0.0, kExclusive, 200.0},
      {"accel_kp_nm_per_mps2", &f.acceleration.kp_nm_per_mps2, 0.0, kExclusive, 1e4},
      {"accel_ki_nm_per_mps", &f.acceleration.ki_nm_per_mps, 0.0, kExclusive, 1e5},
      {"accel_kd_nms_per_mps2", &f.acceleration.kd_nms_per_mps2, 0.0, kExclusive, 1e3},
      {"accel_d_filter_time_s", &f.acceleration.d_filter_time_s, 0.0, kExclusive, 1.0},
      {"roll_speed_band_mps", &f.acceleration.roll_speed_band_mps, 0.0, kExclusive, 10.0},
      {"steer_kp_1", &f.steering.kp_1, 0.0, kExclusive, 10.0},
      {"steer_kd_s", &f.steering.kd_s, 0.0, kExclusive, 1.0},
      {"load_filter_time_s", &f.loads.accel_filter_time_s, 0.0, kExclusive, 1.0},
      {"min_load_fraction_1", &f.loads.min_load_fraction_1, 0.0, kExclusive, 1.0},
  };
  const std::vector<NumberKey> baseline_keys = {
      {"fallback_decel_mps2", &b.sampler.fallback_decel_mps2, 0.0, kExclusive, 30.0},
      {"fallback_stop_speed_mps", &b.sampler.fallback_stop_speed_mps, 0.0, kExclusive, 10.0},
      {"yaw_kp_nm_per_radps", &b.yaw.kp_nm_per_radps, 0.0, kExclusive, 1e5},
      {"understeer_gradient_rads2pm", &b.understeer_gradient_rads2pm, 0.0, kInclusive, 0.1},
      {"load_filter_time_s", &b.loads.accel_filter_time_s, 0.0, kExclusive, 1.0},
      {"min_load_fraction_1", &b.loads.min_load_fraction_1, 0.0, kExclusive, 1.0},
  };
  double slip_ratio_min = 0.0;
  const std::vector<NumberKey> motor_keys = {
      {"slip_ratio_max_1", &m.slip_ratio_max_1, 0.0, kExclusive, 1.0},
      {"slip_ratio_min_1", &slip_ratio_min, -1.0, kInclusive, 0.0},  // sign checked below
      {"slip_speed_min_mps", &m.slip_speed_min_mps, 0.0, kExclusive, 20.0},
      {"kp_nm_per_mps", &m.kp_nm_per_mps, 0.0, kExclusive, 1e5},
      {"ki_nm_per_m", &m.ki_nm_per_m, 0.0, kExclusive, 1e7},
  };
  const std::vector<BoolKey> full_bools = {};  // the aids are a stack's (config/stacks.yaml)
  const std::vector<BoolKey> motor_bools = {{"traction_control", &m.traction_control}};

  std::set<std::string> seen;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const int line = lineOf(it->first);
    const std::string name = it->first.IsScalar() ? it->first.Scalar() : "";
    if (!seen.insert(name).second) throw InputError(file, line, "duplicate section " + name);
    if (name == "full") {
      SectionReader(file, name).read(it->second, line, full_keys, full_bools);
    } else if (name == "baseline") {
      SectionReader(file, name).read(it->second, line, baseline_keys, {});
    } else if (name == "motor") {
      SectionReader(file, name).read(it->second, line, motor_keys, motor_bools);
      if (!(slip_ratio_min < 0.0)) {
        throw InputError(file, lineOf(it->second["slip_ratio_min_1"]),
                         "motor.slip_ratio_min_1 must be negative");
      }
      m.slip_ratio_min_1 = slip_ratio_min;
    } else {
      throw InputError(file, line, "unknown section " + name + " (expected full, baseline, motor)");
    }
  }
  for (const char* section : {"full", "baseline", "motor"}) {
    if (!seen.count(section)) throw InputError(file, 0, std::string("missing section ") + section);
  }
  return c;
}

LlcConfig loadLlcConfig(const std::string& path) { return llcConfigFrom(core::loadYamlFile(path), path); }

MotorControllerParams withVehicle(MotorControllerParams params, const LlcVehicle& vehicle) {
  params.torque_max_nm = vehicle.torque_max_nm;
  params.wheel_radius_m = vehicle.wheel_radius_m;
  return params;
}

std::string defaultLlcConfigPath() { return std::string(CODRIVE_DATA_DIR) + "/config/llc.yaml"; }

}  // namespace codrive::control
