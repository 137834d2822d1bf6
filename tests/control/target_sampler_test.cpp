// Up-sampling, delay shift and fallback of the MPC targets.
#include <gtest/gtest.h>

#include <cmath>

#include "control/target_sampler.hpp"

namespace codrive::control {
namespace {

/// Three samples 25 ms apart starting at t0 with linear ramps.
TargetTrajectory ramp(double t0) {
  TargetTrajectory tr;
  for (int k = 0; k < 3; ++k) {
    tr.t_s.push_back(t0 + 0.025 * k);
    tr.ax_mps2.push_back(1.0 + 2.0 * k);
    tr.vx_mps.push_back(10.0 + k);
    tr.r_radps.push_back(0.1 * k);
    tr.delta_rad.push_back(0.05 * k);
    tr.ddelta_radps.push_back(-0.2 * k);
    tr.fm_n.push_back(100.0 * k);
    tr.mtv_nm.push_back(10.0 * k);
  }
  return tr;
}

TEST(TargetSampler, InterpolatesLinearlyBetweenSamples) {
  TargetSampler sampler({0.0, 5.0, 1.0});
  ASSERT_TRUE(sampler.setTrajectory(ramp(1.0)));
  const LlcTargets at = sampler.sample(1.010, 10.0);  // 40 % into the first segment
  EXPECT_FALSE(at.fallback);
  EXPECT_NEAR(at.ax_mps2, 1.0 + 2.0 * 0.4, 1e-12);
  EXPECT_NEAR(at.vx_mps, 10.4, 1e-12);
  EXPECT_NEAR(at.r_radps, 0.04, 1e-12);
  EXPECT_NEAR(at.delta_rad, 0.02, 1e-12);
  EXPECT_NEAR(at.ddelta_radps, -0.08, 1e-12);
  EXPECT_NEAR(at.fm_n, 40.0, 1e-9);
  const LlcTargets second = sampler.sample(1.040, 11.0);  // 60 % into the second segment
  EXPECT_NEAR(second.ax_mps2, 3.0 + 2.0 * 0.6, 1e-12);
  EXPECT_NEAR(second.r_radps, 0.16, 1e-12);
  // Exactly on a sample.
  EXPECT_NEAR(sampler.sample(1.025, 11.0).delta_rad, 0.05, 1e-12);
}

TEST(TargetSampler, ShiftsByTheConfiguredDelay) {
  TargetSampler shifted({0.015, 5.0, 1.0});
  TargetSampler plain({0.0, 5.0, 1.0});
  ASSERT_TRUE(shifted.setTrajectory(ramp(0.0)));
  ASSERT_TRUE(plain.setTrajectory(ramp(0.0)));
  for (double t : {0.0, 0.004, 0.011, 0.02, 0.03}) {
    const LlcTargets a = shifted.sample(t, 10.0);
    const LlcTargets b = plain.sample(t + 0.015, 10.0);
    EXPECT_NEAR(a.ax_mps2, b.ax_mps2, 1e-12);
    EXPECT_NEAR(a.r_radps, b.r_radps, 1e-12);
  }
  EXPECT_NEAR(shifted.sample(0.0, 10.0).ax_mps2, 1.0 + 2.0 * 0.6, 1e-12);
}

TEST(TargetSampler, KeepsFollowingALateTrajectoryThenSlowsDown) {
  TargetSampler sampler({0.0, 4.0, 1.0});
  ASSERT_TRUE(sampler.setTrajectory(ramp(0.0)));
  // Still inside the old trajectory: normal targets.
  EXPECT_FALSE(sampler.sample(0.049, 12.0).fallback);
  // Past its end: slow-down keeping the last curvature r_last / v_last = 0.2 / 12.
  const LlcTargets late = sampler.sample(0.060, 9.0);
  EXPECT_TRUE(late.fallback);
  EXPECT_DOUBLE_EQ(late.ax_mps2, -4.0);
  EXPECT_NEAR(late.r_radps, 9.0 * 0.2 / 12.0, 1e-12);
  EXPECT_DOUBLE_EQ(late.delta_rad, 0.10);
  EXPECT_DOUBLE_EQ(late.ddelta_radps, 0.0);
  // Near standstill the deceleration fades out, at rest it is zero: no reversing.
  EXPECT_NEAR(sampler.sample(0.5, 0.5).ax_mps2, -2.0, 1e-12);
  EXPECT_DOUBLE_EQ(sampler.sample(0.5, 0.0).ax_mps2, 0.0);
  EXPECT_DOUBLE_EQ(sampler.sample(0.5, 0.0).r_radps, 0.0);
}

TEST(TargetSampler, EmptyTrajectoryMeansSlowDownWithZeroYawRate) {
  TargetSampler sampler({0.02, 5.0, 1.0});
  const LlcTargets t = sampler.sample(3.0, 15.0);
  EXPECT_TRUE(t.fallback);
  EXPECT_DOUBLE_EQ(t.ax_mps2, -5.0);
  EXPECT_DOUBLE_EQ(t.r_radps, 0.0);
  EXPECT_DOUBLE_EQ(t.delta_rad, 0.0);
  // A non-finite time or speed still gives defined targets.
  const LlcTargets odd = sampler.sample(NAN, NAN);
  EXPECT_TRUE(std::isfinite(odd.ax_mps2) && std::isfinite(odd.r_radps));
}

TEST(TargetSampler, RejectsMalformedTrajectoriesAndKeepsThePrevious) {
  TargetSampler sampler({0.0, 5.0, 1.0});
  ASSERT_TRUE(sampler.setTrajectory(ramp(0.0)));
  TargetTrajectory bad = ramp(5.0);
  bad.t_s[2] = bad.t_s[1];  // not increasing
  EXPECT_FALSE(sampler.setTrajectory(bad));
  bad = ramp(5.0);
  bad.r_radps[1] = NAN;
  EXPECT_FALSE(sampler.setTrajectory(bad));
  bad = ramp(5.0);
  bad.ax_mps2.pop_back();
  EXPECT_FALSE(sampler.setTrajectory(bad));
  EXPECT_FALSE(sampler.sample(0.01, 10.0).fallback);  // old one still followed
  // The planner's virtual inputs may be absent.
  TargetTrajectory minimal = ramp(1.0);
  minimal.fm_n.clear();
  minimal.mtv_nm.clear();
  EXPECT_TRUE(sampler.setTrajectory(minimal));
  EXPECT_DOUBLE_EQ(sampler.sample(1.01, 10.0).fm_n, 0.0);
}

TEST(TargetSampler, TimeGoingBackwardsStillInterpolates) {
  TargetSampler sampler({0.0, 5.0, 1.0});
  ASSERT_TRUE(sampler.setTrajectory(ramp(0.0)));
  EXPECT_NEAR(sampler.sample(0.045, 10.0).ax_mps2, 3.0 + 2.0 * 0.8, 1e-12);
  EXPECT_NEAR(sampler.sample(0.005, 10.0).ax_mps2, 1.0 + 2.0 * 0.2, 1e-12);
}

}  // namespace
}  // namespace codrive::control
