// TRO's Euler lap re-integrated stage by stage with RK4: exact where the optimum is steady
// (a circle), a second-order local defect where it is not (the default circuit), and the
// lateral modes' Euler instability found where the car is slow.
#include <gtest/gtest.h>

#include <cmath>

#include "planning/tro_accuracy.hpp"
#include "support/bundled_tro.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::planning {
namespace {

namespace X = model::X;

TEST(TroAccuracy, ASteadyCircleIsExactAndEulerStableAtSpeed) {
  const model::VehicleParams& p = codrive::testing::bundledVehicle();
  const TroResult r = solveTro(p, circleSamples(15.0, 2.0, 2.0, 0.5), testing::bundledTro());
  ASSERT_TRUE(r.optimal) << r.status;
  const TroAccuracy a = troAccuracy(p, r);
  EXPECT_NEAR(a.lap_time_fine_s, r.lap_time_s, 1e-4 * r.lap_time_s) << "steady state: dx/ds = 0 on every stage";
  EXPECT_NEAR(a.lap_time_euler_s, r.lap_time_s, 1e-9);
  EXPECT_LT(a.max_defect[X::kN], 1e-3);
  EXPECT_LT(a.max_defect[X::kVx], 1e-3);
  EXPECT_EQ(a.euler_unstable_stages, 0) << "at " << a.slowest_vx_mps << " m/s";
  EXPECT_GT(a.slowest_vx_mps, 9.0);
}

TEST(TroAccuracy, EulerIsUnstableForTheLateralModesAtLowSpeedAndSubstepsMakeItStable) {
  // m v / (2 C_alpha) shrinks with speed: at 4 m/s a 0.5 m Euler step overshoots the lateral modes
  const model::VehicleParams& p = codrive::testing::bundledVehicle();
  TroSettings slow = testing::bundledTro();
  slow.vmax_mps = 4.0;
  slow.substeps_below_mps = 0.0;  // one step of ds on every stage
  const TroResult r = solveTro(p, circleSamples(15.0, 2.0, 2.0, 0.5), slow);
  ASSERT_TRUE(r.optimal) << r.status;
  const TroAccuracy a = troAccuracy(p, r);
  EXPECT_EQ(a.euler_unstable_stages, r.path.size());
  EXPECT_LE(a.fastest_unstable_vx_mps, 4.0 + 1e-6);
  EXPECT_NE(troAccuracyText(a).find("unstable"), std::string::npos);

  // Substeps below 10 m/s (above the 0.5 m step's limit of about 8.6 m/s): (10 / 4)^2 = 6.25 -> 7
  // steps of ds / 7 on every stage of this lap
  TroSettings substeps = slow;
  substeps.substeps_below_mps = 10.0;
  substeps.max_substeps = 16;
  const TroResult rs = solveTro(p, circleSamples(15.0, 2.0, 2.0, 0.5), substeps);
  ASSERT_TRUE(rs.optimal) << rs.status;
  ASSERT_EQ(rs.substeps.size(), rs.path.size());
  for (int m : rs.substeps) EXPECT_EQ(m, 7);
  const TroAccuracy as = troAccuracy(p, rs);
  EXPECT_EQ(as.euler_unstable_stages, 0);
  // the same steady circle at the speed limit, more accurately
  EXPECT_NEAR(rs.lap_time_s, r.lap_time_s, 1e-3 * r.lap_time_s);
  for (int i = 0; i < model::kNx; ++i) EXPECT_LE(as.max_defect[i], a.max_defect[i] + 1e-9) << "state " << i;
}

TEST(TroAccuracy, SubstepsFollowTheGuessedSpeed) {
  TroSettings s = testing::bundledTro();
  s.substeps_below_mps = 10.0;
  s.max_substeps = 16;
  s.vx_min_mps = 3.0;
  const std::vector<int> m = troStageSubsteps({20.0, 10.0, 9.99, 5.0, 3.0, 1.0}, s);
  EXPECT_EQ(m, (std::vector<int>{1, 1, 2, 4, 12, 12})) << "ceil((10 / max(v, 3))^2)";
  s.max_substeps = 8;
  EXPECT_EQ(troStageSubsteps({3.0}, s), std::vector<int>{8});
  s.substeps_below_mps = 0.0;
  EXPECT_EQ(troStageSubsteps({3.0, 20.0}, s), (std::vector<int>{1, 1}));
}

TEST(TroAccuracy, TheFineIntegrationHasConverged) {
  const model::VehicleParams& p = codrive::testing::bundledVehicle();
  TroResult r = solveTro(p, circleSamples(15.0, 2.0, 2.0, 0.5), testing::bundledTro());
  ASSERT_TRUE(r.optimal) << r.status;
  // a lap that is not steady: every stage steers at 0.3 rad/s more than the optimum
  for (model::Input& u : r.u) u(model::U::kDDelta) += 0.3;
  const TroAccuracy a1 = troAccuracy(p, r, 1e-3), a2 = troAccuracy(p, r, 2.5e-4);
  EXPECT_NEAR(a1.lap_time_fine_s, a2.lap_time_fine_s, 1e-6 * a2.lap_time_fine_s);
  for (int i = 0; i < model::kNx; ++i) EXPECT_NEAR(a1.max_defect[i], a2.max_defect[i], 1e-6 + 1e-4 * a2.max_defect[i]);
  EXPECT_GT(a1.max_defect[X::kDelta], 0.3 * 0.5 / 15.0 * 0.5) << "the steering moved a stage's worth away from TRO's";
}

}  // namespace
}  // namespace codrive::planning
