// A stack's share of the planning model's grip (config/stacks.yaml, planning_grip_1) is
// applied to lambda alone (the stacks file's own checks: tests/loop/stack_spec_test.cpp).
#include <gtest/gtest.h>

#include "planning/planning_grip.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::planning {
namespace {

TEST(PlanningGrip, ScalesLambdaAndNothingElse) {
  const model::VehicleParams p = codrive::testing::bundledVehicle();
  const model::VehicleParams q = withPlanningGrip(p, 0.9);
  EXPECT_DOUBLE_EQ(q.ellipse_lambda, 0.9 * p.ellipse_lambda);
  EXPECT_DOUBLE_EQ(q.ellipse_rho_long, p.ellipse_rho_long);
  EXPECT_DOUBLE_EQ(q.tyre_front.d_1, p.tyre_front.d_1);
  EXPECT_DOUBLE_EQ(q.mass_kg, p.mass_kg);
}

}  // namespace
}  // namespace codrive::planning
