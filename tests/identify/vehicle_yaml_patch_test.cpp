// Writing identified values into a vehicle file's text keeps everything else, comments
// included, and never touches the plant's keys of the same name.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "identify/vehicle_yaml_patch.hpp"
#include "model/vehicle_params.hpp"
#include "sim/car/car_params.hpp"
#include "support/temp_dir.hpp"

namespace codrive::identify {
namespace {

const std::string kVehicleYaml = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";

std::string readAll(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The message of patchVehicleYaml's InputError for `values` on `text` ("" when none is thrown).
std::string refusal(const std::string& text, const std::map<std::string, double>& values) {
  try {
    patchVehicleYaml(text, values, "", "f.yaml");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "f.yaml");
    return e.message();
  }
  return "";
}

bool holds(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

const std::string kSmallFile =
    "aero:\n  drag_coeff_ns2pm2: 1.0   # keep me\ntyre:\n  front:\n    pacejka_b_1: 2.0\nsim:\n  aero:\n"
    "    drag_coeff_ns2pm2: 3.0 # plant\n";

TEST(VehicleYamlPatch, ReplacesOnlyThePlanningValues) {
  const std::string out = patchVehicleYaml(
      kSmallFile, {{"aero.drag_coeff_ns2pm2", 1.5}, {"tyre.front.pacejka_b_1", 0.25}}, "made by a test", "f.yaml");
  EXPECT_EQ(out,
            "# identify: made by a test\naero:\n  drag_coeff_ns2pm2: 1.5   # keep me\ntyre:\n  front:\n"
            "    pacejka_b_1: 0.25\nsim:\n  aero:\n    drag_coeff_ns2pm2: 3.0 # plant\n");
  const std::string missing = refusal(kSmallFile, {{"aero.lift_coeff_ns2pm2", 1.0}});
  EXPECT_TRUE(holds(missing, "no key 'aero.lift_coeff_ns2pm2'")) << "a key of the table the text lacks: " << missing;
  EXPECT_EQ(patchVehicleYaml(out, {}, "again", "f.yaml").rfind("# identify: again\naero:\n", 0), 0u)
      << "the previous header is replaced, not stacked";
}

// Only the planning model's keys (model::vehicleParamsTable) are written: a misspelt key, a key
// without its section and the plant's own key of the same name are refused by name.
TEST(VehicleYamlPatch, KeyNotInTheTableIsRefusedByName) {
  for (const std::string key : {"aero.drag_coef_ns2pm2", "drag_coeff_ns2pm2", "sim.aero.drag_coeff_ns2pm2"}) {
    const std::string message = refusal(kSmallFile, {{key, 0.5}});
    EXPECT_TRUE(holds(message, "'" + key + "' is not a key")) << key << ": " << message;
  }
}

// A value the loader would refuse is never written: the message names the key, the value and
// the range. The value is judged as written (six digits), the range's ends included.
TEST(VehicleYamlPatch, ValueOutsideItsKeyRangeIsRefused) {
  const std::string high = refusal(kSmallFile, {{"tyre.front.pacejka_b_1", 1500.0}});
  EXPECT_TRUE(holds(high, "'tyre.front.pacejka_b_1' = 1500.0 is outside the physical range [0.01, 1000]")) << high;
  const std::string low = refusal(kSmallFile, {{"aero.drag_coeff_ns2pm2", -0.1}});
  EXPECT_TRUE(holds(low, "'aero.drag_coeff_ns2pm2' = -0.1 is outside the physical range [0, 1000]")) << low;
  const std::string nan = refusal(kSmallFile, {{"aero.drag_coeff_ns2pm2", std::nan("")}});
  EXPECT_TRUE(holds(nan, "'aero.drag_coeff_ns2pm2' = nan")) << nan;
  EXPECT_EQ(refusal(kSmallFile, {{"tyre.front.pacejka_b_1", 1e3}, {"aero.drag_coeff_ns2pm2", 0.0}}), "");
  EXPECT_EQ(refusal(kSmallFile, {{"tyre.front.pacejka_b_1", 1000.0000001}}), "") << "written as 1000.0";
  EXPECT_NE(refusal(kSmallFile, {{"tyre.front.pacejka_b_1", 3.0}, {"aero.drag_coeff_ns2pm2", 1e4}}), "")
      << "one value out of range refuses the whole patch";
}

TEST(VehicleYamlPatch, BundledFileStillLoadsWithNewValues) {
  const std::string out =
      patchVehicleYaml(readAll(kVehicleYaml),
                       {{"tyre.front.pacejka_b_1", 11.25}, {"tyre.rear.pacejka_d_1", 1.4321},
                        {"aero.drag_coeff_ns2pm2", 0.61234}, {"chassis.yaw_inertia_kgm2", 117.5}},
                       "identified", kVehicleYaml);
  const test::TempDir dir;
  const std::string path = dir.write("patched_vehicle.yaml", out);
  const model::VehicleParams p = model::loadVehicleParams(path);
  EXPECT_DOUBLE_EQ(p.tyre_front.b_1, 11.25);
  EXPECT_DOUBLE_EQ(p.tyre_rear.d_1, 1.4321);
  EXPECT_DOUBLE_EQ(p.tyre_front.d_1, model::loadVehicleParams(kVehicleYaml).tyre_front.d_1) << "untouched values stay";
  EXPECT_DOUBLE_EQ(p.drag_coeff_ns2pm2, 0.61234);
  EXPECT_DOUBLE_EQ(p.yaw_inertia_kgm2, 117.5);
  const sim::CarParams car = sim::loadCarParams(path);
  EXPECT_DOUBLE_EQ(car.aero.drag_coeff_ns2pm2, 0.7) << "the plant's own drag stays";
  EXPECT_DOUBLE_EQ(car.chassis.yaw_inertia_kgm2, 110.0);
  EXPECT_NE(out.find("# gotthard without driver"), std::string::npos) << "comments are kept";
}

TEST(VehicleYamlPatch, NumbersReadBackToSixDigits) {
  EXPECT_EQ(yamlNumber(0.603954785), "0.603955");
  EXPECT_EQ(yamlNumber(180.0), "180.0");
  EXPECT_EQ(yamlNumber(1.99), "1.99");
}

}  // namespace
}  // namespace codrive::identify
