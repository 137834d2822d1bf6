// The vehicle file loader: the default file loads; every bad input names file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "core/settings_table.hpp"
#include "model/vehicle_params.hpp"
#include "support/settings_table_checks.hpp"
#include "support/temp_dir.hpp"

namespace codrive::model {
namespace {

const std::string kDefault = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";

std::string readAll(const std::string& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// This process's own temporary directory.
const test::TempDir& scratch() {
  static const test::TempDir dir("vehicle_params");
  return dir;
}

std::string writeTemp(const std::string& name, const std::string& text) { return scratch().write(name, text); }

/// Expects an InputError for `path` mentioning `needle` and, when line > 0, that line.
void expectError(const std::string& path, const std::string& needle, int line = 0) {
  try {
    loadVehicleParams(path);
    FAIL() << "accepted bad input, expected: " << needle;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  }
}

int lineOf(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

/// `text` with its nth (0-based) line that starts with `key` (indentation included) replaced by
/// `to` (no newline: the line is removed). Keys, not values: the planning values are identified.
std::string replacedLine(const std::string& text, const std::string& key, int nth, const std::string& to) {
  std::size_t pos = 0;
  for (int seen = 0;; ++seen) {
    pos = text.find("\n" + key, pos) + 1;
    if (seen == nth) break;
  }
  const std::size_t end = text.find('\n', pos);
  return text.substr(0, pos) + (to.empty() ? "" : to + "\n") + text.substr(end + 1);
}

TEST(VehicleParams, DefaultFileLoads) {
  const VehicleParams p = loadVehicleParams(kDefault);
  EXPECT_DOUBLE_EQ(p.mass_kg, 190.0);
  EXPECT_DOUBLE_EQ(p.lf_m + p.lr_m, 1.53);
  EXPECT_NEAR(p.fm_max_n, 2.0 * 375.0 / 0.231, 1.0);
}

// No competing defaults: a car is what a file says, and an unset parameter is rejected by name.
TEST(VehicleParams, UnsetParametersAreRejectedByKey) {
  EXPECT_THROW(validate(VehicleParams{}, "none"), InputError);
  const VehicleParams bundled = loadVehicleParams(kDefault);
  const auto list = parameterList(bundled);
  EXPECT_EQ(list.size(), 29u);
  const std::string text = readAll(kDefault);
  for (const auto& [key, value] : list) {
    EXPECT_TRUE(std::isfinite(value)) << key;
    const std::string leaf = key.substr(key.rfind('.') + 1);
    EXPECT_NE(text.find(leaf + ":"), std::string::npos) << key << " is not a key of the vehicle file";
  }
  VehicleParams p = bundled;
  p.ellipse_lambda = kUnset;
  try {
    validate(p, "car.yaml");
    FAIL() << "an unset lambda was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("friction_ellipse.lambda_1"), std::string::npos) << e.what();
  }
}

// The table's every key is the bundled file's: the values in effect echo it, each at its path.
TEST(VehicleParams, TableKeysRoundTripThroughTheBundledFile) {
  const YAML::Node file = YAML::LoadFile(kDefault);
  const nlohmann::json echo = core::settingsJson(vehicleParamsTable(), loadVehicleParams(kDefault));
  EXPECT_EQ(testing::leafCount(echo), static_cast<int>(vehicleParamsTable().size()));
  for (const std::string& key : core::settingKeys(vehicleParamsTable())) {
    const auto [path, name] = core::splitKey(key);
    const nlohmann::json* at = &echo;
    for (const std::string& part : path) {
      ASSERT_TRUE(at->contains(part)) << key;
      at = &at->at(part);
    }
    ASSERT_TRUE(at->contains(name)) << key;
    const YAML::Node value = testing::valueAt(file, key);
    ASSERT_TRUE(value.IsScalar()) << key << " is not in the bundled file";
    EXPECT_EQ(at->at(name).get<double>(), value.as<double>()) << key;
  }
}

// A value just outside a key's range (either end) is refused, naming the key at its line.
TEST(VehicleParams, ValueJustOutsideItsRangeIsRefusedByKey) {
  const std::string base = readAll(kDefault);
  struct Case {
    std::string key, line_key;
    int nth;  ///< the line_key's occurrence
    bool above;
  };
  for (const Case& c : {Case{"chassis.mass_kg", "  mass_kg:", 0, false},
                        Case{"tyre.rear.pacejka_c_1", "    pacejka_c_1:", 1, true},
                        Case{"limits.fm_min_n", "  fm_min_n:", 0, true},
                        Case{"limits.delta_max_rad", "  delta_max_rad:", 0, false},
                        Case{"friction_ellipse.lambda_1", "  lambda_1:", 0, true}}) {
    const std::string value_line =
        c.line_key + " " + testing::justOutside(testing::settingOf(vehicleParamsTable(), c.key), c.above);
    const std::string t = replacedLine(base, c.line_key, c.nth, value_line);
    expectError(writeTemp("outside.yaml", t), "'" + c.key + "' = ", lineOf(t, value_line));
    expectError(writeTemp("outside.yaml", t), "physical range");
  }
}

TEST(VehicleParams, TyreIsReadPerAxle) {
  const std::string base = readAll(kDefault);
  const std::string t = replacedLine(replacedLine(base, "    pacejka_d_1:", 0, "    pacejka_d_1: 1.55"),
                                     "    pacejka_d_1:", 1, "    pacejka_d_1: 1.45");
  const VehicleParams p = loadVehicleParams(writeTemp("axles.yaml", t));
  EXPECT_DOUBLE_EQ(p.tyre_front.d_1, 1.55);
  EXPECT_DOUBLE_EQ(p.tyre_rear.d_1, 1.45);
}

TEST(VehicleParams, KeyThatIsNotANameIsBadInput) {
  // Found by fuzzing: a list as a key made yaml-cpp's bad conversion escape the loader.
  const std::string base = readAll(kDefault);
  const std::string t = replaced(base, "mass_kg: 190.0", "mass_kg: 190.0\n  ? [mass_kg]\n  : 1");
  expectError(writeTemp("list_key.yaml", t), "a key of 'chassis' is not a name", lineOf(t, "? [mass_kg]"));
  expectError(writeTemp("top_list_key.yaml", "? [a, b]\n: 1\n" + base), "a key of 'the top level' is not a name", 1);
}

TEST(VehicleParams, BadInputsNameFileLineAndKey) {
  const std::string base = readAll(kDefault);
  expectError("/nonexistent/vehicle.yaml", "cannot open");
  expectError(scratch().path(), "directory");
  expectError(writeTemp("empty.yaml", ""), "empty");
  expectError(writeTemp("junk.yaml", std::string("\x01\x02\x7f\xfe junk", 9)), "binary");
  {
    const std::string t = replaced(base, "mass_kg: 190.0", "mass_kg: -3");
    expectError(writeTemp("neg.yaml", t), "chassis.mass_kg", lineOf(t, "mass_kg"));
  }
  {
    const std::string t = replaced(base, "mass_kg: 190.0", "mass_kg: heavy");
    expectError(writeTemp("nan.yaml", t), "not a number", lineOf(t, "mass_kg"));
  }
  {
    const std::string t = replaced(base, "mass_kg: 190.0", "mass_kg: nan");
    expectError(writeTemp("nan2.yaml", t), "finite", lineOf(t, "mass_kg"));
  }
  {
    const std::string t = replaced(base, "mass_kg: 190.0", "mass_kg: 1e300");
    expectError(writeTemp("huge.yaml", t), "physical range", lineOf(t, "mass_kg"));
  }
  {
    const std::string t = replaced(base, "mass_kg: 190.0", "mass_kg: 190.0\n  masss_kg: 190.0");
    expectError(writeTemp("unknown.yaml", t), "unknown key 'chassis.masss_kg'", lineOf(t, "masss_kg"));
  }
  {
    const std::string t = replaced(base, "mass_kg: 190.0", "mass_kg: 190.0\n  mass_kg: 200.0");
    expectError(writeTemp("dup.yaml", t), "duplicate key", lineOf(t, "mass_kg: 200"));
  }
  {
    const std::string t = replacedLine(base, "  yaw_inertia_kgm2:", 0, "");
    expectError(writeTemp("missing.yaml", t), "missing key 'chassis.yaw_inertia_kgm2'");
  }
  {
    const std::string t = replaced(replaced(base, "lf_m: 0.765", "lf_m: 0.0"), "lr_m: 0.765", "lr_m: 0.0");
    expectError(writeTemp("wheelbase.yaml", t), "lf_m + chassis.lr_m");
  }
  {
    const std::string t = replacedLine(base, "    pacejka_c_1:", 0, "    pacejka_c_1: -1.38");
    expectError(writeTemp("sign.yaml", t), "tyre.front.pacejka_c_1", lineOf(t, "pacejka_c_1"));
  }
  {
    const std::string t = replaced(base, "  rear:\n", "  back:\n");
    expectError(writeTemp("rear.yaml", t), "missing key 'tyre.rear'");
  }
  {
    const std::string t = replacedLine(base, "    pacejka_d_1:", 1, "    pacejka_d_1: 1.60\n    pacejka_d_1: 1.7");
    expectError(writeTemp("dup_rear.yaml", t), "duplicate key 'tyre.rear.pacejka_d_1'", lineOf(t, "pacejka_d_1: 1.7"));
  }
  {
    const std::string t = replacedLine(base, "    pacejka_d_1:", 1, "    pacejka_d_1: 1.60\n    pacejka_e_1: 0.1");
    expectError(writeTemp("unknown_rear.yaml", t), "unknown key 'tyre.rear.pacejka_e_1'", lineOf(t, "pacejka_e_1"));
  }
  {
    const std::string t = replacedLine(base, "    pacejka_d_1:", 1, "");
    expectError(writeTemp("missing_rear.yaml", t), "missing key 'tyre.rear.pacejka_d_1'");
  }
  expectError(writeTemp("syntax.yaml", "chassis: [1, 2\n"), "YAML");
  expectError(writeTemp("list.yaml", "- 1\n- 2\n"), "map");
}

}  // namespace
}  // namespace codrive::model
