// codrive's interior-point solver and Ipopt on the same TRO problems (FSG 2019, cones and centre
// line, at the stack's track margin): both optimal, the same lap time within 0.1 % and the same
// line within a few centimetres.
#include <gtest/gtest.h>

#include <cstdlib>

#include "planning/raceline.hpp"
#include "support/bundled_tro.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::planning {
namespace {

namespace X = model::X;

class TroSolversAgree : public ::testing::TestWithParam<const char*> {};

TEST_P(TroSolversAgree, SameLapAndLine) {
  track::TrackOptions opt;
  opt.safety_margin_m = track::kStackTrackMargin_m;
  const track::ReferencePath track =
      track::loadTrack(testing::bundledFile(std::string("data/tracks/") + GetParam()), opt);
  const PathSamples path = samplePath(track, 0.5);
  TroSettings own = testing::bundledTro(), ref = testing::bundledTro();
  own.solver = "codrive";
  ref.solver = "ipopt";
  if (std::getenv("CODRIVE_IPM_PRINT")) own.ocp_ipm.print_level = std::atoi(std::getenv("CODRIVE_IPM_PRINT"));
  if (std::getenv("CODRIVE_IPOPT_PRINT")) ref.ipopt.print_level = 5;
  const TroResult a = solveTro(testing::bundledVehicle(), path, own);
  const TroResult b = solveTro(testing::bundledVehicle(), path, ref);
  ASSERT_TRUE(a.optimal) << troFailureText(a);
  ASSERT_TRUE(b.optimal) << troFailureText(b);
  EXPECT_EQ(a.solver, "codrive");
  EXPECT_EQ(b.solver, "ipopt");
  EXPECT_LE(a.max_constraint_violation, 1e-6) << a.worst_violation;
  EXPECT_NEAR(a.lap_time_s, b.lap_time_s, 1e-3 * b.lap_time_s);
  double worst_n = 0.0;
  for (int k = 0; k < path.size(); ++k) worst_n = std::max(worst_n, std::abs(a.x[k](X::kN) - b.x[k](X::kN)));
  EXPECT_LT(worst_n, 0.05) << "lateral offsets of the two lines differ by up to " << worst_n << " m";
  std::printf("%s: codrive %.4f s in %d iterations (%.3f s), ipopt %.4f s in %d iterations (%.3f s), |dn| <= %.4f m\n",
              GetParam(), a.lap_time_s, a.iterations, a.solve_time_s, b.lap_time_s, b.iterations, b.solve_time_s,
              worst_n);
}

INSTANTIATE_TEST_SUITE_P(Fsg2019, TroSolversAgree, ::testing::Values("fsg2019_cones.csv", "fsg2019_centerline.csv"),
                         [](const auto& info) { return info.index == 0 ? std::string("Cones") : std::string("CentreLine"); });

}  // namespace
}  // namespace codrive::planning

namespace codrive::planning {
namespace {

// The baseline's line: M_tv fixed at zero (an input whose bounds coincide: a stiff pin). Both
// solvers optimal, the own one without falling back to Ipopt, the same lap within 0.1 %; on the
// default circuit a pin too stiff for the Riccati's singularity test made it crawl to "acceptable".
class TroSolversAgreeWithoutTorqueVectoring : public ::testing::TestWithParam<const char*> {};

TEST_P(TroSolversAgreeWithoutTorqueVectoring, SameLap) {
  track::TrackOptions opt;
  opt.safety_margin_m = track::kStackTrackMargin_m;
  const PathSamples path =
      samplePath(track::loadTrack(testing::bundledFile(std::string("data/tracks/") + GetParam()), opt), 0.5);
  TroSettings own = testing::bundledTro(), ref = testing::bundledTro();
  own.torque_vectoring = ref.torque_vectoring = false;
  own.solver = "codrive";
  ref.solver = "ipopt";
  const TroResult a = solveTro(testing::bundledVehicle(), path, own);
  const TroResult b = solveTro(testing::bundledVehicle(), path, ref);
  ASSERT_TRUE(a.optimal) << troFailureText(a);
  ASSERT_TRUE(b.optimal) << troFailureText(b);
  EXPECT_EQ(a.solver, "codrive") << a.status;
  EXPECT_LE(a.iterations, 100);
  EXPECT_NEAR(a.lap_time_s, b.lap_time_s, 1e-3 * b.lap_time_s);
  for (const model::Input& u : a.u) EXPECT_NEAR(u(model::U::kMtv), 0.0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Tracks, TroSolversAgreeWithoutTorqueVectoring,
                         ::testing::Values("fsg2019_cones.csv", "default_circuit.csv"),
                         [](const auto& info) { return info.index == 0 ? std::string("Fsg2019Cones") : std::string("DefaultCircuit"); });

}  // namespace
}  // namespace codrive::planning
