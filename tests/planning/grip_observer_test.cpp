// The online longitudinal grip correction: a car that brakes less than planned is found out, a
// car that follows the plan (even late) is not, and the factor never promises more grip.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "planning/grip_observer.hpp"

namespace codrive::planning {
namespace {

constexpr double kTick_s = 0.025;  // MPC-Curv's 40 Hz

GripObserverSettings shipped() {  // config/mpc.yaml, grip_observer:
  GripObserverSettings s;
  s.enabled = true;
  s.active_above_mps2 = 12.0;
  s.memory_s = 6.0;
  s.min_weight_s = 0.5;
  s.max_factor_1 = 1.5;
  return s;
}

/// A lap-like a_x plan: 3 s of driving at 8 m/s^2, then 1 s of braking at 20 m/s^2.
double plannedAx(double t_s) { return std::fmod(t_s, 4.0) < 3.0 ? 8.0 : -20.0; }

/// Drives the observer for 30 s with a car that achieves `share` of the planned a_x, `lag_s` late.
double factorFor(double share, double lag_s, GripObserverSettings s = shipped()) {
  GripObserver g(s);
  for (double t = lag_s; t < 30.0; t += kTick_s) g.update(kTick_s, plannedAx(t), share * plannedAx(t - lag_s));
  return g.factor();
}

TEST(GripObserver, FindsACarThatBrakesLessThanPlanned) {
  EXPECT_NEAR(factorFor(0.8, 0.0), 1.25, 1e-6);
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
  for (int k = 0; k < 10; ++k) g.update(kTick_s, -20.0, -10.0);  // 0.25 s: below min_weight_s
  EXPECT_DOUBLE_EQ(g.factor(), 1.0);
  g.update(NAN, -20.0, -10.0);
  g.update(kTick_s, NAN, -10.0);
  g.update(kTick_s, -20.0, INFINITY);
  EXPECT_DOUBLE_EQ(g.factor(), 1.0);
}

}  // namespace
}  // namespace codrive::planning
