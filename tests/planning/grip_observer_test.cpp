// The online grip correction: a car that brakes or corners less than planned is found out, a car
// that follows the plan (even late) is not, and the factor never promises more grip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planning/grip_observer.hpp"

namespace codrive::planning {
namespace {

constexpr double kTick_s = 0.025;  // MPC-Curv's 40 Hz

const GripCorrectionSettings& shippedBoth() {
  static const GripCorrectionSettings s = loadGripObserverSettings(std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml");
  return s;
}
GripObserverSettings shipped() { return shippedBoth().braking; }

/// 30 s of `planned` (t) against a car that reaches `share` of it `lag_s` late.
template <class Plan>
double factorAgainst(const GripObserverSettings& s, Plan planned, double share, double lag_s) {
  GripObserver g(s);
  for (double t = lag_s; t < 30.0; t += kTick_s) g.update(kTick_s, planned(t), share * planned(t - lag_s));
  return g.factor();
}

/// Braking zones of a lap: 1 s at 20 m/s^2 every 4 s.
double factorFor(double share, double lag_s, GripObserverSettings s = shipped()) {
  return factorAgainst(s, [](double t) { return std::fmod(t, 4.0) < 3.0 ? 0.0 : 20.0; }, share, lag_s);
}

TEST(GripObserver, ShippedSettingsAreOnAndBounded) {
  for (const GripObserverSettings& s : {shippedBoth().braking, shippedBoth().lateral}) {
    EXPECT_TRUE(s.enabled);
    EXPECT_GT(s.active_above_mps2, 5.0) << "near the limit only, not in every gentle corner";
    EXPECT_GE(s.max_factor_1, 1.0);
    EXPECT_LE(s.max_factor_1, 1.5);
  }
}

TEST(GripObserver, FindsACarThatBrakesLessThanPlanned) {
  EXPECT_NEAR(factorFor(0.8, 0.0), 1.25, 1e-6) << "the model's grip over the car's, though the plan adapts";
  EXPECT_NEAR(factorFor(0.9, 0.03), 1.0 / 0.9, 0.02);
}

TEST(GripObserver, ACarThatFollowsThePlanLateIsNotCorrected) {
  EXPECT_NEAR(factorFor(1.0, 0.0), 1.0, 1e-9);
  EXPECT_NEAR(factorFor(1.0, 0.05), 1.0, 0.02) << "a lag counts its ramp out as well as its ramp in";
}

TEST(GripObserver, NeverPromisesMoreGripThanTheModelNorCutsBeyondItsBound) {
  EXPECT_DOUBLE_EQ(factorFor(1.2, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(factorFor(0.3, 0.0), 1.5);
}

TEST(GripObserver, DisabledOrWithoutEvidenceItIsOne) {
  GripObserverSettings off = shipped();
  off.enabled = false;
  EXPECT_DOUBLE_EQ(factorFor(0.7, 0.0, off), 1.0);
  GripObserver g(shipped());
  for (int k = 0; k < 10; ++k) g.update(kTick_s, 20.0, 10.0);  // 0.25 s: below min_weight_s
  EXPECT_DOUBLE_EQ(g.factor(), 1.0);
  g.update(NAN, 20.0, 10.0);
  g.update(kTick_s, NAN, 10.0);
  g.update(kTick_s, 20.0, INFINITY);
  EXPECT_DOUBLE_EQ(g.factor(), 1.0);
}

/// Corners of a lap: 2 s at 15 m/s^2 of |v_x r| every 5 s, ramped in and out over 0.3 s.
double lateralFactorFor(double share, double lag_s) {
  auto corners = [](double t) {
    const double c = std::fmod(t, 5.0);
    return 15.0 * std::clamp(std::min(c, 2.3 - c) / 0.3, 0.0, 1.0);
  };
  return factorAgainst(shippedBoth().lateral, corners, share, lag_s);
}

TEST(GripObserver, FindsACarThatCornersLessThanPlannedWithinItsBound) {
  EXPECT_NEAR(lateralFactorFor(1.0, 0.05), 1.0, 0.02) << "a yaw response that lags the plan is no understeer";
  EXPECT_NEAR(lateralFactorFor(0.92, 0.05), 1.0 / 0.92, 0.02) << "the model's grip over the car's";
  EXPECT_DOUBLE_EQ(lateralFactorFor(0.5, 0.0), shippedBoth().lateral.max_factor_1);
}

}  // namespace
}  // namespace codrive::planning
