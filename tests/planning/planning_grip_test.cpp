// Each stack's share of the planning model's grip (config/mpc.yaml, planning_grip:): read
// strictly, applied to lambda alone, never above the identified model's.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/error.hpp"
#include "planning/planning_grip.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::planning {
namespace {

std::string shippedFile() { return std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml"; }

TEST(PlanningGrip, ShippedSharesAreAMarginNotAPromise) {
  const PlanningGrip g = loadPlanningGrip(shippedFile());
  for (const char* stack : {"full", "baseline"}) {
    EXPECT_GT(g.forStack(stack), 0.5) << stack;
    EXPECT_LE(g.forStack(stack), 1.0) << stack;
  }
  EXPECT_THROW(g.forStack("fast"), std::invalid_argument);
}

TEST(PlanningGrip, ScalesLambdaAndNothingElse) {
  const model::VehicleParams p = codrive::testing::bundledVehicle();
  const model::VehicleParams q = withPlanningGrip(p, 0.9);
  EXPECT_DOUBLE_EQ(q.ellipse_lambda, 0.9 * p.ellipse_lambda);
  EXPECT_DOUBLE_EQ(q.ellipse_rho_long, p.ellipse_rho_long);
  EXPECT_DOUBLE_EQ(q.tyre_front.d_1, p.tyre_front.d_1);
  EXPECT_DOUBLE_EQ(q.mass_kg, p.mass_kg);
}

TEST(PlanningGrip, AShareAboveTheModelNamesFileAndLine) {
  std::ifstream in(shippedFile());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "  baseline_1: ";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, key + "1.2");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::string path = ::testing::TempDir() + "/mpc_grip_share.yaml";
  std::ofstream(path) << text;
  try {
    loadPlanningGrip(path);
    FAIL() << "accepted a share above 1";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(std::string(e.what()).find("baseline_1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace codrive::planning
