#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "core/settings_table.hpp"
#include "sim/car/car_params.hpp"
#include "support/sim_test_util.hpp"
#include "support/settings_table_checks.hpp"
#include "support/temp_dir.hpp"

namespace codrive::sim {
namespace {

/// This process's own scratch directory, removed at its exit: the same test of another checkout
/// running at the same time writes files of the same names.
const std::string& scratch() {
  static const codrive::test::TempDir dir("sim_vehicle");
  static const std::string path = dir.path();
  return path;
}

std::string readDefault() {
  std::ifstream in(test::vehiclePath());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// 1-based line of the first occurrence of `needle` inside the sim section.
int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t sim = text.find("\nsim:");
  const std::size_t at = text.find(needle, sim);
  if (at == std::string::npos) return -1;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

std::string replaceInSim(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from, text.find("\nsim:"));
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

struct Failure {
  int line = -2;
  std::string message;
};

Failure loadText(const std::string& text) {
  // one file per test: ctest runs the cases of this suite in parallel
  const std::string path = scratch() + "/sim_vehicle_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
  std::ofstream(path) << text;
  try {
    loadCarParams(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return {e.line(), e.message()};
  }
  return {};
}

TEST(CarParams, DefaultFileLoads) {
  const CarParams& p = test::defaultCar();
  EXPECT_DOUBLE_EQ(p.chassis.mass_kg, 190.0);
  EXPECT_DOUBLE_EQ(p.chassis.wheelbase_m(), 1.53);
  EXPECT_DOUBLE_EQ(p.wheels.radius_m, 0.231);
  EXPECT_DOUBLE_EQ(p.powertrain.motor_torque_max_nm, 375.0);
  EXPECT_DOUBLE_EQ(p.powertrain.motor_power_max_w, 38400.0);
  EXPECT_FALSE(p.powertrain.hydraulic_brakes);
  EXPECT_DOUBLE_EQ(p.tyre.lateral.b_1, 12.56);
  EXPECT_DOUBLE_EQ(p.tyre.lateral.c_1, 1.38);
  EXPECT_DOUBLE_EQ(p.tyre.lateral.e_1, -0.58);
  EXPECT_TRUE(p.sensors.noise_enabled);
  EXPECT_DOUBLE_EQ(p.delays.sensors_s, 0.01);
  EXPECT_DOUBLE_EQ(p.delays.sensors_unstamped_s, 0.005);
  EXPECT_DOUBLE_EQ(p.delays.steering_s, 0.02);
  EXPECT_DOUBLE_EQ(p.delays.torque_bus_s, 0.003);
  EXPECT_DOUBLE_EQ(p.delays.mpc_computation_s, 0.005);
  EXPECT_EQ(p.integration.substeps_1, 1);
  EXPECT_NEAR(p.equivalentMass_kg(), 190.0 + 4 * 0.4 / (0.231 * 0.231), 1e-12);
  // The plant's own figures: relaxation lengths, suspension, load sensitivity.
  EXPECT_DOUBLE_EQ(p.tyre.relaxation_length_lat_m, 0.3);
  EXPECT_DOUBLE_EQ(p.tyre.relaxation_length_long_m, 0.15);
  EXPECT_DOUBLE_EQ(p.tyre.relaxation_blend_speed_mps, 2.0);
  EXPECT_DOUBLE_EQ(p.tyre.nominal_load_n, 600.0);
  EXPECT_LE(p.tyre.load_sensitivity_1, -0.1);
  EXPECT_DOUBLE_EQ(p.suspension.unsprung_mass_kg, 48.0);
  EXPECT_DOUBLE_EQ(p.suspension.roll_stiffness_front_nm_per_deg, 150.0);
  EXPECT_DOUBLE_EQ(p.suspension.roll_stiffness_rear_nm_per_deg, 220.0);
  EXPECT_DOUBLE_EQ(p.suspension.pitch_stiffness_nm_per_deg, 600.0);
  EXPECT_DOUBLE_EQ(p.suspension.roll_damping_ratio_1, 0.7);
  EXPECT_DOUBLE_EQ(p.suspension.pitch_centre_height_m, 0.04);
  // the accumulator's charge limit (the brake blend); no constant estimator biases
  EXPECT_DOUBLE_EQ(p.powertrain.charge_power_max_w, 40000.0);
  EXPECT_EQ(p.sensors.yaw_rate_bias_radps, 0.0);
  EXPECT_EQ(p.sensors.vy_bias_mps, 0.0);
  EXPECT_EQ(p.sensors.ax_bias_mps2, 0.0);
}

// The table's every key is the bundled file's: the values in effect echo it, each at its path.
TEST(CarParams, TableKeysRoundTripThroughTheBundledFile) {
  const YAML::Node file = YAML::LoadFile(test::vehiclePath());
  const nlohmann::json echo = core::settingsJson(carParamsTable(), loadCarParams(test::vehiclePath()));
  EXPECT_EQ(testing::leafCount(echo), static_cast<int>(carParamsTable().size()));
  ASSERT_EQ(echo.size(), 1u) << "every key is under sim:";
  for (const core::Setting<CarParams>& k : carParamsTable()) {
    const auto [path, name] = core::splitKey(k.key);
    const nlohmann::json* at = &echo;
    for (const std::string& part : path) {
      ASSERT_TRUE(at->contains(part)) << k.key;
      at = &at->at(part);
    }
    ASSERT_TRUE(at->contains(name)) << k.key;
    const nlohmann::json& echoed = at->at(name);
    const YAML::Node value = testing::valueAt(file, k.key);
    ASSERT_TRUE(value.IsScalar()) << k.key << " is not in the bundled file";
    switch (k.kind) {
      case core::SettingKind::kNumber: EXPECT_EQ(echoed.get<double>(), value.as<double>()) << k.key; break;
      case core::SettingKind::kInteger: EXPECT_EQ(echoed.get<int>(), value.as<int>()) << k.key; break;
      case core::SettingKind::kFlag: EXPECT_EQ(echoed.get<bool>(), value.as<bool>()) << k.key; break;
      case core::SettingKind::kText: EXPECT_EQ(echoed.get<std::string>(), value.as<std::string>()) << k.key; break;
    }
  }
}

// A value just outside a key's range (either end) is refused, naming the key at its line.
TEST(CarParams, ValueJustOutsideItsRangeIsRefusedByKey) {
  struct Case {
    std::string key, from;  ///< from: the key's line in the bundled file, up to its value
    bool above;
  };
  for (const Case& c : {Case{"sim.chassis.mass_kg", "mass_kg: 190.0", false},
                        Case{"sim.tyre.longitudinal.c_1", "c_1: 1.38", true},
                        Case{"sim.tyre.load_sensitivity_1", "load_sensitivity_1: -0.1", true},
                        Case{"sim.sensors.yaw_rate_bias_radps", "yaw_rate_bias_radps: 0.0", false},
                        Case{"sim.integration.substeps_1", "substeps_1: 1", true},
                        Case{"sim.integration.substeps_1", "substeps_1: 1", false}}) {
    const std::string to = c.from.substr(0, c.from.find(':') + 2) +
                           testing::justOutside(testing::settingOf(carParamsTable(), c.key), c.above);
    const std::string text = replaceInSim(readDefault(), c.from, to);
    const Failure f = loadText(text);
    EXPECT_EQ(f.line, lineOf(text, to)) << to;
    EXPECT_NE(f.message.find("'" + c.key + "' = "), std::string::npos) << f.message;
    EXPECT_NE(f.message.find("physical range"), std::string::npos) << f.message;
  }
}

TEST(CarParams, ChargePowerAndBiasesAreRequiredAndChecked) {
  for (const auto& [from, to, key] :
       {std::tuple<std::string, std::string, std::string>{"charge_power_max_w: 40000.0", "charge_power_max_w: -1.0",
                                                          "sim.powertrain.charge_power_max_w"},
        {"yaw_rate_bias_radps: 0.0", "yaw_rate_bias_radps: 0.7", "sim.sensors.yaw_rate_bias_radps"},
        {"vy_bias_mps: 0.0", "vy_bias_mps: x", "sim.sensors.vy_bias_mps"},
        {"ax_bias_mps2: 0.0", "ax_bias_mps2: -25.0", "sim.sensors.ax_bias_mps2"}}) {
    const std::string text = replaceInSim(readDefault(), from, to);
    const Failure f = loadText(text);
    EXPECT_EQ(f.line, lineOf(text, to)) << to;
    EXPECT_NE(f.message.find(key), std::string::npos) << f.message;
  }
  for (const std::string key : {"charge_power_max_w", "vy_bias_mps"}) {
    std::string text = readDefault();
    const std::size_t at = text.find("    " + key + ":", text.find("\nsim:"));
    ASSERT_NE(at, std::string::npos) << key;
    text.erase(at, text.find('\n', at) + 1 - at);
    const Failure f = loadText(text);
    EXPECT_NE(f.message.find(key), std::string::npos) << key << ": " << f.message;
  }
}

TEST(CarParams, OldLoadTransferSectionIsUnknown) {
  const std::string text = replaceInSim(readDefault(), "  suspension:",
                                        "  load_transfer:\n    time_constant_s: 0.02\n  suspension:");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "  load_transfer:"));
  EXPECT_NE(f.message.find("sim.load_transfer"), std::string::npos) << f.message;
}

TEST(CarParams, UnsprungMassMustLeaveASprungMass) {
  const std::string text =
      replaceInSim(readDefault(), "unsprung_mass_kg: 48.0", "unsprung_mass_kg: 170.0");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "unsprung_mass_kg: 170.0"));
  EXPECT_NE(f.message.find("sim.suspension.unsprung_mass_kg"), std::string::npos) << f.message;
}

TEST(CarParams, RollCentreAboveTheCogIsRejected) {
  const std::string text = replaceInSim(readDefault(), "roll_centre_height_rear_m: 0.05",
                                        "roll_centre_height_rear_m: 0.3");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "roll_centre_height_rear_m: 0.3"));
  EXPECT_NE(f.message.find("sim.suspension.roll_centre_height_rear_m"), std::string::npos)
      << f.message;
}

TEST(CarParams, RelaxationLengthIsRequiredAndPositive) {
  std::string text = readDefault();
  const std::size_t at = text.find("    relaxation_length_lat_m:", text.find("\nsim:"));
  ASSERT_NE(at, std::string::npos);
  const std::string missing = text.substr(0, at) + text.substr(text.find('\n', at) + 1);
  Failure f = loadText(missing);
  EXPECT_NE(f.message.find("sim.tyre.relaxation_length_lat_m"), std::string::npos) << f.message;
  const std::string zero =
      replaceInSim(readDefault(), "relaxation_length_long_m: 0.15", "relaxation_length_long_m: 0.0");
  f = loadText(zero);
  EXPECT_EQ(f.line, lineOf(zero, "relaxation_length_long_m: 0.0"));
  EXPECT_NE(f.message.find("sim.tyre.relaxation_length_long_m"), std::string::npos) << f.message;
}

TEST(CarParams, DuplicateSuspensionKeyNamesKeyAndLine) {
  const std::string text = replaceInSim(readDefault(), "    pitch_damping_ratio_1: 0.7",
                                        "    pitch_damping_ratio_1: 0.7\n    pitch_damping_ratio_1: 0.9");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "pitch_damping_ratio_1: 0.9"));
  EXPECT_NE(f.message.find("duplicate"), std::string::npos) << f.message;
}

TEST(CarParams, UnknownKeyNamesKeyAndLine) {
  std::string text = replaceInSim(readDefault(), "    cog_height_m: 0.262",
                                  "    cog_height_m: 0.262\n    cog_hieght_m: 0.3");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "cog_hieght_m"));
  EXPECT_NE(f.message.find("sim.chassis.cog_hieght_m"), std::string::npos) << f.message;
}

TEST(CarParams, DuplicateKeyNamesKeyAndLine) {
  std::string text = replaceInSim(readDefault(), "    inertia_kgm2: 0.4",
                                  "    inertia_kgm2: 0.4\n    inertia_kgm2: 0.5");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "inertia_kgm2: 0.5"));
  EXPECT_NE(f.message.find("duplicate"), std::string::npos) << f.message;
  EXPECT_NE(f.message.find("sim.wheels.inertia_kgm2"), std::string::npos) << f.message;
}

TEST(CarParams, MissingKeyIsNamed) {
  const std::string text = replaceInSim(readDefault(), "    torque_bus_s: 0.003", "    torque_bus_x: 0.003");
  std::string removed = readDefault();
  const std::size_t at = removed.find("    sensors_s: 0.01");
  removed.erase(at, removed.find('\n', at) + 1 - at);  // the whole line
  const Failure f = loadText(removed);
  // The section that lacks the key: its header or its first line.
  EXPECT_GE(f.line, lineOf(removed, "  delays:"));
  EXPECT_LE(f.line, lineOf(removed, "  delays:") + 1);
  EXPECT_NE(f.message.find("sim.delays.sensors_s"), std::string::npos) << f.message;
  // an unknown (misspelt) delay names itself and its line
  const Failure g = loadText(text);
  EXPECT_NE(g.message.find("sim.delays."), std::string::npos) << g.message;
}

TEST(CarParams, OldScatteredDelayKeysAreRejected) {
  // every latency lives in sim.delays; the old keys are unknown now
  for (const auto& [anchor, key] : {std::pair<std::string, std::string>{"    rate_max_radps: 1.0", "delay_s"},
                                    std::pair<std::string, std::string>{"    noise_pos_m: 0.02", "latency_s"}}) {
    const std::string text = replaceInSim(readDefault(), anchor, anchor + "\n    " + key + ": 0.01");
    const Failure f = loadText(text);
    EXPECT_EQ(f.line, lineOf(text, key + ": 0.01")) << key;
    EXPECT_NE(f.message.find(key), std::string::npos) << f.message;
  }
}

TEST(CarParams, UnstampedLatencyIsPartOfTheSensorLatency) {
  // at most sensors_s: the stamp cannot hide more latency than there is
  const std::string text = replaceInSim(readDefault(), "    sensors_unstamped_s: 0.005", "    sensors_unstamped_s: 0.011");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "sensors_unstamped_s: 0.011"));
  EXPECT_NE(f.message.find("sim.delays.sensors_unstamped_s"), std::string::npos) << f.message;
  EXPECT_NE(f.message.find("sim.delays.sensors_s"), std::string::npos) << f.message;
  // and not negative
  const std::string negative = replaceInSim(readDefault(), "    sensors_unstamped_s: 0.005", "    sensors_unstamped_s: -0.001");
  const Failure g = loadText(negative);
  EXPECT_EQ(g.line, lineOf(negative, "sensors_unstamped_s: -0.001"));
  EXPECT_NE(g.message.find("sim.delays.sensors_unstamped_s"), std::string::npos) << g.message;
  // all of it, or none, is fine
  for (const char* edge : {"    sensors_unstamped_s: 0.01", "    sensors_unstamped_s: 0.0"})
    EXPECT_EQ(loadText(replaceInSim(readDefault(), "    sensors_unstamped_s: 0.005", edge)).line, -2) << edge;
}

TEST(CarParams, DuplicateDelayKeyNamesKeyAndLine) {
  const std::string text =
      replaceInSim(readDefault(), "    steering_s: 0.02", "    steering_s: 0.02\n    steering_s: 0.03");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "steering_s: 0.03"));
  EXPECT_NE(f.message.find("sim.delays.steering_s"), std::string::npos) << f.message;
}

TEST(CarParams, NonNumericValueNamesKeyAndLine) {
  const std::string text = replaceInSim(readDefault(), "drag_coeff_ns2pm2: 0.7", "drag_coeff_ns2pm2: 0.7x");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "drag_coeff_ns2pm2: 0.7x"));
  EXPECT_NE(f.message.find("sim.aero.drag_coeff_ns2pm2"), std::string::npos) << f.message;
}

TEST(CarParams, NonPositiveMassIsRejected) {
  for (const char* bad : {"-190.0", "0.0", ".nan", ".inf", "1e9"}) {
    const std::string text =
        replaceInSim(readDefault(), "mass_kg: 190.0", std::string("mass_kg: ") + bad);
    const Failure f = loadText(text);
    EXPECT_EQ(f.line, lineOf(text, std::string("mass_kg: ") + bad)) << bad;
    EXPECT_NE(f.message.find("sim.chassis.mass_kg"), std::string::npos) << f.message;
  }
}

TEST(CarParams, FlagMustBeBoolean) {
  const std::string text =
      replaceInSim(readDefault(), "hydraulic_brakes: false", "hydraulic_brakes: sometimes");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "hydraulic_brakes: sometimes"));
  EXPECT_NE(f.message.find("sim.powertrain.hydraulic_brakes"), std::string::npos) << f.message;
}

TEST(CarParams, FractionalSubstepsAreRejected) {
  const std::string text = replaceInSim(readDefault(), "substeps_1: 1 ", "substeps_1: 1.5 ");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "substeps_1: 1.5"));
  EXPECT_NE(f.message.find("sim.integration.substeps_1"), std::string::npos) << f.message;
}

TEST(CarParams, MissingSectionAndMissingFile) {
  std::string text = readDefault();
  text = text.substr(0, text.find("\nsim:") + 1);
  const Failure f = loadText(text);
  EXPECT_NE(f.message.find("missing"), std::string::npos) << f.message;
  EXPECT_NE(f.message.find("sim"), std::string::npos) << f.message;
  EXPECT_THROW(loadCarParams("/nonexistent/vehicle.yaml"), InputError);
}

TEST(CarParams, MagicFormulaShapeIsChecked) {
  // C <= 1 has no force peak; the loader refuses it rather than simulating nonsense.
  const std::string text = replaceInSim(readDefault(), "c_1: 1.38", "c_1: 0.9");
  const Failure f = loadText(text);
  EXPECT_EQ(f.line, lineOf(text, "c_1: 0.9"));
  EXPECT_NE(f.message.find("sim.tyre.longitudinal.c_1"), std::string::npos) << f.message;
}

}  // namespace
}  // namespace codrive::sim
