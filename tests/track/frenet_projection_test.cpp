// Frenet projection (x, y, psi) -> (s, n, mu) and back, global and local.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/angles.hpp"
#include "track/reference_path.hpp"
#include "track_test_support.hpp"

namespace codrive::track {
namespace {

class DefaultTrackProjection : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { path_ = new ReferencePath(loadTrack(testing::bundledTrack("default_circuit.csv"))); }
  static void TearDownTestSuite() { delete path_; }
  static ReferencePath* path_;
};
ReferencePath* DefaultTrackProjection::path_ = nullptr;

TEST_F(DefaultTrackProjection, GlobalRoundTripWithinOneMillimetre) {
  const ReferencePath& p = *path_;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> us(0.0, p.length()), un(-0.98, 0.98);
  for (int i = 0; i < 3000; ++i) {
    const double s = us(rng);
    const double f = un(rng);
    const double n = f > 0 ? f * p.widthLeft(s) : f * p.widthRight(s);
    const Eigen::Vector2d xy = p.toCartesian(s, n);
    const FrenetPose pose = p.project(xy.x(), xy.y());
    ASSERT_LT((p.toCartesian(pose.s_m, pose.n_m) - xy).norm(), 1e-3) << "s = " << s << " n = " << n;
    ASSERT_LT(std::abs(p.deltaS(s, pose.s_m)), 1e-3) << "s = " << s << " n = " << n;
    ASSERT_NEAR(pose.n_m, n, 1e-3);
    ASSERT_GE(pose.s_m, 0.0);
    ASSERT_LT(pose.s_m, p.length());
  }
}

TEST_F(DefaultTrackProjection, LocalRoundTripFromAGuess) {
  const ReferencePath& p = *path_;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> us(0.0, p.length()), un(-0.98, 0.98), ug(-3.0, 3.0);
  for (int i = 0; i < 3000; ++i) {
    const double s = us(rng);
    const double f = un(rng);
    const double n = f > 0 ? f * p.widthLeft(s) : f * p.widthRight(s);
    const Eigen::Vector2d xy = p.toCartesian(s, n);
    const FrenetPose pose = p.project(xy.x(), xy.y(), 0.0, s + ug(rng));
    ASSERT_LT((p.toCartesian(pose.s_m, pose.n_m) - xy).norm(), 1e-3) << "s = " << s;
    ASSERT_LT(std::abs(p.deltaS(s, pose.s_m)), 1e-3) << "s = " << s;
  }
}

TEST_F(DefaultTrackProjection, HeadingErrorIsWrapped) {
  const ReferencePath& p = *path_;
  for (double s = 0.0; s < p.length(); s += 3.1) {
    for (double mu : {0.0, 0.4, -1.2, 3.0, -3.1}) {
      const Eigen::Vector2d xy = p.toCartesian(s, 0.5);
      const FrenetPose pose = p.project(xy.x(), xy.y(), p.heading(s) + mu + core::kTwoPi, s);
      EXPECT_NEAR(pose.mu_rad, mu, 1e-6);
    }
  }
}

TEST_F(DefaultTrackProjection, FollowsACarAroundTheLapWithLocalUpdates) {
  // A car weaving across the track at 1 kHz and 20 m/s: 2 cm steps, each projection seeded
  // with the previous s (the simulator's use).
  const ReferencePath& p = *path_;
  double s_guess = 0.0;
  for (double s = 0.0; s < 2.0 * p.length(); s += 0.02) {
    const double n = 1.5 * std::sin(s / 7.0);
    const Eigen::Vector2d xy = p.toCartesian(s, n);
    const FrenetPose pose = p.project(xy.x(), xy.y(), 0.0, s_guess);
    ASSERT_LT(std::abs(p.deltaS(s, pose.s_m)), 1e-4) << "s = " << s;
    ASSERT_NEAR(pose.n_m, n, 1e-4);
    s_guess = pose.s_m;
  }
}

TEST(FrenetProjection, PointsFarOutsideStillProjectToTheNearestPoint) {
  const ReferencePath p = loadTrack(testing::bundledTrack("circle_r15.csv"));
  // On a circle centred at (0, 15) the foot point of any outside point is along its ray.
  for (double a = 0.0; a < core::kTwoPi; a += 0.37) {
    const Eigen::Vector2d xy(40.0 * std::sin(a), 15.0 - 40.0 * std::cos(a));
    const FrenetPose global = p.project(xy.x(), xy.y());
    const FrenetPose local = p.project(xy.x(), xy.y(), 0.0, global.s_m + 20.0);
    EXPECT_NEAR(global.n_m, -25.0, 5e-3);
    EXPECT_NEAR(local.n_m, -25.0, 5e-3);
    EXPECT_NEAR(p.deltaS(global.s_m, local.s_m), 0.0, 1e-6);
    EXPECT_NEAR(p.deltaS(global.s_m, a * 15.0), 0.0, 2e-2);
  }
}

TEST(FrenetProjection, NonFiniteInputGivesNaN) {
  const ReferencePath p = loadTrack(testing::bundledTrack("circle_r15.csv"));
  EXPECT_TRUE(std::isnan(p.project(NAN, 0.0).s_m));
  EXPECT_TRUE(std::isnan(p.project(0.0, INFINITY, 0.0, 1.0).n_m));
  EXPECT_NEAR(p.project(0.0, 0.5, 0.0, NAN).n_m, 0.5, 2e-3);  // bad guess: global search
}

}  // namespace
}  // namespace codrive::track
