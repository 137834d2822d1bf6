// config/llc.yaml: the bundled file loads; bad files name key and line.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "control/llc_config.hpp"
#include "core/error.hpp"
#include "support/bundled_llc.hpp"

namespace codrive::control {
namespace {

std::string bundledText() {
  std::ifstream in(defaultLlcConfigPath());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Replaces the first occurrence of `from` in the bundled file.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = bundledText();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

/// Expects an InputError whose message contains `word` and whose line is `line`.
void expectError(const std::string& text, const std::string& word, int line) {
  try {
    parseLlcConfig(text, "llc.yaml");
    FAIL() << "accepted; expected an error about " << word;
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find(word), std::string::npos) << e.message();
    EXPECT_EQ(e.line(), line) << e.message();
    EXPECT_EQ(e.file(), "llc.yaml");
  }
}

TEST(LlcConfig, BundledFileLoadsWithItsValues) {
  const LlcConfig c = loadLlcConfig(defaultLlcConfigPath());
  EXPECT_DOUBLE_EQ(c.full.sampler.delay_shift_s, 0.06);
  EXPECT_FALSE(c.full.adaptive_shift) << "an aid: the stack switches it on (config/stacks.yaml)";
  EXPECT_FALSE(c.full.yaw_schedule.enabled) << "an aid: the stack switches it on";
  EXPECT_DOUBLE_EQ(c.full.steering_lag.configured_s, 0.066);
  EXPECT_DOUBLE_EQ(c.full.yaw.kp_nm_per_radps, 5000.0);
  EXPECT_DOUBLE_EQ(c.full.acceleration.ki_nm_per_mps, 200.0);
  EXPECT_DOUBLE_EQ(c.full.steering.kd_s, 0.02);
  EXPECT_DOUBLE_EQ(c.baseline.sampler.delay_shift_s, 0.0);  // no delay shift: none read
  EXPECT_DOUBLE_EQ(c.baseline.understeer_gradient_rads2pm, 0.001);
  EXPECT_TRUE(c.motor.traction_control);
  EXPECT_DOUBLE_EQ(c.motor.slip_ratio_min_1, -0.12);
  LlcVehicle car = testing::bundledLlcVehicle();
  car.torque_max_nm = 300.0;
  const MotorControllerParams m = withVehicle(c.motor, car);
  EXPECT_DOUBLE_EQ(m.torque_max_nm, 300.0);
  EXPECT_NO_THROW(MotorController{m});
  EXPECT_NO_THROW(Llc(c.full, car));
  EXPECT_NO_THROW(BaselineLlc(c.baseline, car, 0.025));
}

// The structs hold no tuning of their own: what no file set is rejected, not run with.
TEST(LlcConfig, UnsetGainsAndVehicleDataAreRejected) {
  const LlcConfig c = loadLlcConfig(defaultLlcConfigPath());
  const LlcVehicle car = testing::bundledLlcVehicle();
  EXPECT_THROW(Llc(LlcGains{}, car), InputError);
  EXPECT_THROW(BaselineLlc(BaselineLlcGains{}, car, 0.025), InputError);
  EXPECT_THROW(MotorController{MotorControllerParams{}}, InputError);
  EXPECT_THROW(Llc(c.full, LlcVehicle{}), InputError);
  EXPECT_THROW(BaselineLlc(c.baseline, LlcVehicle{}, 0.025), InputError);
  LlcGains no_yaw = c.full;
  no_yaw.yaw.kp_nm_per_radps = kUnset;
  EXPECT_THROW(Llc(no_yaw, car), InputError);
  LlcGains no_schedule = c.full;
  no_schedule.yaw_schedule.enabled = true;  // the yaw_gain_schedule aid, with a delay no file set
  no_schedule.yaw_schedule.actuation_delay_s = kUnset;
  EXPECT_THROW(Llc(no_schedule, car), InputError);
}

TEST(LlcConfig, UnknownKeyNamesKeyAndLine) {
  const std::string text = edited("  steer_kd_s:", "  steer_ki_1: 1.0\n  steer_kd_s:");
  expectError(text, "unknown key 'full.steer_ki_1'", lineOf(text, "steer_ki_1"));
}

TEST(LlcConfig, MissingKeyNamesKeyAndSection) {
  const std::string text = edited("  kp_nm_per_mps: 200.0", "");
  expectError(text, "missing key 'motor.kp_nm_per_mps'", lineOf(text, "motor:"));
}

TEST(LlcConfig, BadNumberNamesKeyAndLine) {
  std::string text = edited("accel_kp_nm_per_mps2: 20.0", "accel_kp_nm_per_mps2: 20x");
  expectError(text, "full.accel_kp_nm_per_mps2", lineOf(text, "accel_kp_nm_per_mps2"));
  text = edited("yaw_kp_nm_per_radps: 5000.0", "yaw_kp_nm_per_radps: .nan");
  expectError(text, "full.yaw_kp_nm_per_radps", lineOf(text, "yaw_kp_nm_per_radps"));
  text = edited("fallback_decel_mps2: 5.0", "fallback_decel_mps2: 1e300");
  expectError(text, "outside", lineOf(text, "1e300"));
}

TEST(LlcConfig, NonPositiveGainIsRejected) {
  const std::string text = edited("steer_kp_1: 0.5", "steer_kp_1: 0.0");
  expectError(text, "full.steer_kp_1", lineOf(text, "steer_kp_1"));
  const std::string slip = edited("slip_ratio_min_1: -0.12", "slip_ratio_min_1: 0.12");
  expectError(slip, "slip_ratio_min_1", lineOf(slip, "slip_ratio_min_1"));
}

TEST(LlcConfig, DuplicateKeyAndSectionAreRejected) {
  std::string text = edited("  steer_kd_s: 0.02", "  steer_kd_s: 0.02\n  steer_kd_s: 0.03");
  expectError(text, "duplicate key 'full.steer_kd_s'", lineOf(text, "steer_kd_s: 0.03"));
  text = bundledText() + "\nmotor:\n  traction_control: false\n";
  expectError(text, "duplicate key 'motor'", static_cast<int>(std::count(text.begin(), text.end(), '\n')) - 1);
}

TEST(LlcConfig, BadBoolMissingSectionAndSyntax) {
  std::string text = edited("traction_control: true", "traction_control: 1");
  expectError(text, "traction_control", lineOf(text, "traction_control"));
  expectError("full: {}\n", "missing", 1);
  expectError("full: [1, 2\n", "YAML", 2);
  EXPECT_THROW(loadLlcConfig("/nonexistent/llc.yaml"), InputError);
}

}  // namespace
}  // namespace codrive::control
