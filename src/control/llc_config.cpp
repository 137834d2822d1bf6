#include "control/llc_config.hpp"

#include "core/error.hpp"
#include "core/yaml_strict.hpp"

namespace codrive::control {

const core::SettingsTable<LlcConfig>& llcConfigTable() {
  using S = LlcConfig;
  // full: the paper's LLC (its aids are a stack's, config/stacks.yaml); baseline: the paper's
  // baseline; motor: traction control
  static const core::SettingsTable<S> table = {
      {"full.delay_shift_s", "s", 0.0, 0.5, [](S& s) -> auto& { return s.full.sampler.delay_shift_s; }},
      {"full.steering_lag_reference_s", "s", 0.0, 0.5, [](S& s) -> auto& { return s.full.steering_lag.configured_s; }},
      {"full.estimate_age_reference_s", "s", 0.0, 0.5, [](S& s) -> auto& { return s.full.estimate_age_reference_s; }},
      {"full.steering_lag_min_s", "s", 0.0, 0.5, [](S& s) -> auto& { return s.full.steering_lag.min_s; }},
      {"full.steering_lag_max_s", "s", 0.0, 0.5, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.steering_lag.max_s; }},
      {"full.steering_lag_step_s", "s", 0.0, 0.1, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.steering_lag.step_s; }},
      {"full.steering_lag_memory_s", "s", 0.0, 100.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.steering_lag.forgetting_time_s; }},
      {"full.steering_lag_min_contrast_1", "1", 0.0, 100.0,
       [](S& s) -> auto& { return s.full.steering_lag.min_contrast_1; }},
      {"full.steering_lag_min_spread_rad", "rad", 0.0, 1.0,
       [](S& s) -> auto& { return s.full.steering_lag.min_spread_rad; }},
      {"full.fallback_decel_mps2", "m/s^2", 0.0, 30.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.sampler.fallback_decel_mps2; }},
      {"full.fallback_stop_speed_mps", "m/s", 0.0, 10.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.sampler.fallback_stop_speed_mps; }},
      {"full.yaw_kp_nm_per_radps", "N m s/rad", 0.0, 1e5, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.yaw.kp_nm_per_radps; }},
      {"full.yaw_reference_delay_s", "s", 0.0, 1.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.yaw_schedule.reference_delay_s; }},
      {"full.yaw_actuation_delay_s", "s", 0.0, 1.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.yaw_schedule.actuation_delay_s; }},
      {"full.yaw_full_gain_below_mps", "m/s", 0.0, 200.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.yaw_schedule.full_gain_below_mps; }},
      {"full.accel_kp_nm_per_mps2", "N m s^2/m", 0.0, 1e4, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.acceleration.kp_nm_per_mps2; }},
      {"full.accel_ki_nm_per_mps", "N m s/m", 0.0, 1e5, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.acceleration.ki_nm_per_mps; }},
      {"full.accel_kd_nms_per_mps2", "N m s^3/m", 0.0, 1e3, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.acceleration.kd_nms_per_mps2; }},
      {"full.accel_d_filter_time_s", "s", 0.0, 1.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.acceleration.d_filter_time_s; }},
      {"full.roll_speed_band_mps", "m/s", 0.0, 10.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.acceleration.roll_speed_band_mps; }},
      {"full.steer_kp_1", "1", 0.0, 10.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.steering.kp_1; }},
      {"full.steer_kd_s", "s", 0.0, 1.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.steering.kd_s; }},
      {"full.load_filter_time_s", "s", 0.0, 1.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.loads.accel_filter_time_s; }},
      {"full.min_load_fraction_1", "1", 0.0, 1.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.full.loads.min_load_fraction_1; }},
      {"baseline.fallback_decel_mps2", "m/s^2", 0.0, 30.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.baseline.sampler.fallback_decel_mps2; }},
      {"baseline.fallback_stop_speed_mps", "m/s", 0.0, 10.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.baseline.sampler.fallback_stop_speed_mps; }},
      {"baseline.yaw_kp_nm_per_radps", "N m s/rad", 0.0, 1e5, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.baseline.yaw.kp_nm_per_radps; }},
      {"baseline.understeer_gradient_rads2pm", "rad s^2/m", 0.0, 0.1,
       [](S& s) -> auto& { return s.baseline.understeer_gradient_rads2pm; }},
      {"baseline.load_filter_time_s", "s", 0.0, 1.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.baseline.loads.accel_filter_time_s; }},
      {"baseline.min_load_fraction_1", "1", 0.0, 1.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.baseline.loads.min_load_fraction_1; }},
      {"motor.slip_ratio_max_1", "1", 0.0, 1.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.motor.slip_ratio_max_1; }},
      {"motor.slip_ratio_min_1", "1", -1.0, 0.0, [](S& s) -> auto& { return s.motor.slip_ratio_min_1; }},
      {"motor.slip_speed_min_mps", "m/s", 0.0, 20.0, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.motor.slip_speed_min_mps; }},
      {"motor.kp_nm_per_mps", "N m s/m", 0.0, 1e5, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.motor.kp_nm_per_mps; }},
      {"motor.ki_nm_per_m", "N m/m", 0.0, 1e7, core::LowerBound::kExclusive,
       [](S& s) -> auto& { return s.motor.ki_nm_per_m; }},
      {"motor.traction_control", [](S& s) -> auto& { return s.motor.traction_control; }},
  };
  return table;
}

LlcConfig parseLlcConfig(const std::string& yaml_text, const std::string& file) {
  return llcConfigFrom(core::parseYamlText(yaml_text, file), file);
}

LlcConfig llcConfigFrom(const YAML::Node& doc, const std::string& file) {
  core::YamlSection root(doc, file, "");
  LlcConfig c;
  core::loadSettings(llcConfigTable(), root, c);
  if (!(c.motor.slip_ratio_min_1 < 0.0))
    throw InputError(file, root.section("motor").lineOf("slip_ratio_min_1"), "motor.slip_ratio_min_1 must be negative");
  root.finish();
  return c;
}

LlcConfig loadLlcConfig(const std::string& path) { return llcConfigFrom(core::loadYamlFile(path), path); }

MotorControllerParams withVehicle(MotorControllerParams params, const LlcVehicle& vehicle) {
  params.torque_max_nm = vehicle.torque_max_nm;
  params.wheel_radius_m = vehicle.wheel_radius_m;
  return params;
}

}  // namespace codrive::control
