// Writing identified values into a vehicle file's text keeps everything else, comments
// included, and never touches the plant's keys of the same name.
#include <gtest/gtest.h>

#include <fstream>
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

TEST(VehicleYamlPatch, ReplacesOnlyThePlanningValues) {
  const std::string text = "a:\n  x_m: 1.0   # keep me\n  b:\n    x_m: 2.0\nsim:\n  a:\n    x_m: 3.0 # plant\n";
  const std::string out = patchVehicleYaml(text, {{"a.x_m", 1.5}, {"a.b.x_m", 0.25}}, "made by a test", "f.yaml");
  EXPECT_EQ(out, "# identify: made by a test\na:\n  x_m: 1.5   # keep me\n  b:\n    x_m: 0.25\nsim:\n  a:\n    x_m: 3.0 # plant\n");
  EXPECT_THROW(patchVehicleYaml(text, {{"a.y_m", 1.0}}, "", "f.yaml"), InputError);
  EXPECT_EQ(patchVehicleYaml(out, {}, "again", "f.yaml").rfind("# identify: again\na:\n", 0), 0u)
      << "the previous header is replaced, not stacked";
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
