// The online grip correction against a car in the loop: a plan made with the factor in force, a
// car that achieves what its grip allows of it, late. A car short of grip is found out within a
// few corners, one that follows its plan (even late) is not, a cautious start is given back on a
// car that has the grip, and the factor never promises more grip than the model's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "planning/grip_observer.hpp"

namespace codrive::planning {
namespace {

constexpr double kTick_s = 0.025;  // MPC-Curv's 40 Hz
constexpr double kLimit_mps2 = 15.0;  // the model's limit at the speed (lambda D F_N / m)

const GripCorrectionSettings& shipped() {
  static const GripCorrectionSettings s = loadGripObserverSettings(std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml");
  return s;
}

/// Corners of a lap: 2 s at the plan's limit every 5 s, ramped in and out over 0.3 s.
double demand_1(double t_s) {
  const double c = std::fmod(t_s, 5.0);
  return std::clamp(std::min(c, 2.3 - c) / 0.3, 0.0, 1.0);
}

struct Lap {
  double factor_1 = 1.0;        ///< at the end
  double worst_excess_1 = 0.0;  ///< the plan's largest ask over the car's grip, past the first `settle_s`
  double slowest_1 = 1e9;       ///< the plan's smallest limit over the car's, past `settle_s`
};

/// `duration_s` of corners planned at the limit over the factor in force, against a car that
/// reaches `grip_1` of the model's limit, `lag_s` late.
Lap drive(GripObserverSettings s, double grip_1, double lag_s, double duration_s, double settle_s = 1e9) {
  GripObserver g(s);
  std::deque<double> asked;  // the plan's asks, oldest first, for the car's lag
  const auto lag_ticks = static_cast<std::size_t>(std::lround(lag_s / kTick_s));
  Lap lap;
  for (double t = 0.0; t < duration_s; t += kTick_s) {
    const double limit = kLimit_mps2 / g.factor();
    const double planned = limit * demand_1(t);
    asked.push_back(planned);
    const double late = asked.size() > lag_ticks ? asked[asked.size() - 1 - lag_ticks] : 0.0;
    if (asked.size() > lag_ticks + 1) asked.pop_front();
    const double achieved = std::min(late, grip_1 * kLimit_mps2);
    if (t > settle_s) {
      lap.worst_excess_1 = std::max(lap.worst_excess_1, limit / (grip_1 * kLimit_mps2) - 1.0);
      lap.slowest_1 = std::min(lap.slowest_1, limit / (grip_1 * kLimit_mps2));
    }
    g.update(kTick_s, planned, achieved, limit);
  }
  lap.factor_1 = g.factor();
  return lap;
}

TEST(GripObserver, ShippedSettingsAreOnAndBounded) {
  for (const GripObserverSettings& s : {shipped().braking, shipped().lateral}) {
    EXPECT_TRUE(s.enabled);
    EXPECT_GT(s.active_share_1, 0.5) << "near the limit only, not in every gentle corner";
    EXPECT_GE(s.max_factor_1, 1.0);
    EXPECT_DOUBLE_EQ(s.start_factor_1, 1.0) << "the cautious start is an aid of its own";
  }
  EXPECT_GE(shipped().lateral.max_factor_1, 1.0 / 0.65) << "a track 35 % less grippy than the model's";
  EXPECT_GT(shipped().cautious_start_factor_1, 1.0);
  EXPECT_LE(shipped().cautious_start_factor_1, shipped().lateral.max_factor_1);
}

TEST(GripObserver, ACarThatFollowsThePlanLateIsNotCorrected) {
  EXPECT_DOUBLE_EQ(drive(shipped().lateral, 1.0, 0.0, 60.0).factor_1, 1.0);
  EXPECT_DOUBLE_EQ(drive(shipped().lateral, 1.0, 0.05, 60.0).factor_1, 1.0)
      << "a lag counts its ramp out as well as its ramp in";
  EXPECT_DOUBLE_EQ(drive(shipped().lateral, 1.2, 0.05, 60.0).factor_1, 1.0) << "never more grip than the model's";
}

TEST(GripObserver, FindsACarShortOfGripWithinAFewCornersAndHoldsItsLimit) {
  for (const double grip : {0.9, 0.75, 0.65}) {
    // after three corners the plan asks at most the dead band and a probe (the recovery over a
    // corner) beyond the car's grip, and it is not much slower than the car
    const Lap lap = drive(shipped().lateral, grip, 0.05, 60.0, 15.0);
    EXPECT_LE(lap.worst_excess_1, 0.15) << grip;
    EXPECT_GE(lap.slowest_1, 0.93) << grip;
  }
}

TEST(GripObserver, ACautiousStartIsGivenBackOnACarWithTheGripAndHoldsOnOneWithout) {
  GripObserverSettings cautious = shipped().lateral;
  cautious.start_factor_1 = shipped().cautious_start_factor_1;
  // a dry lap: 24 s with a third near the limit, back at the model's grip
  EXPECT_NEAR(drive(cautious, 1.0, 0.05, 30.0).factor_1, 1.0, 0.03);
  // a wet one: the start is near the car's limit, and the plan never asks much more than it has
  EXPECT_LE(drive(cautious, 0.65, 0.05, 60.0, 0.0).worst_excess_1, 0.15);
}

TEST(GripObserver, NeverCutsBeyondItsBound) {
  EXPECT_DOUBLE_EQ(drive(shipped().lateral, 0.3, 0.0, 60.0).factor_1, shipped().lateral.max_factor_1);
}

TEST(GripObserver, DisabledOrWithoutEvidenceItIsOne) {
  GripObserverSettings off = shipped().lateral;
  off.enabled = false;
  off.start_factor_1 = 1.4;
  EXPECT_DOUBLE_EQ(drive(off, 0.6, 0.0, 60.0).factor_1, 1.0);
  GripObserver g(shipped().lateral);
  for (int k = 0; k < 10; ++k) g.update(kTick_s, 20.0, 10.0, 20.0);  // 0.25 s: below min_weight_s
  EXPECT_DOUBLE_EQ(g.factor(), 1.0);
  g.update(NAN, 20.0, 10.0, 20.0);
  g.update(kTick_s, NAN, 10.0, 20.0);
  g.update(kTick_s, 20.0, INFINITY, 20.0);
  g.update(kTick_s, 20.0, 10.0, NAN);
  EXPECT_DOUBLE_EQ(g.factor(), 1.0);
}

TEST(GripObserver, TheLimitIsTheModelsFrictionEllipseAtTheSpeed) {
  model::VehicleParams p;
  p.mass_kg = 200.0;
  p.lf_m = 0.8;
  p.lr_m = 0.7;
  p.lift_coeff_ns2pm2 = 2.0;
  p.tyre_front.d_1 = 1.5;
  p.tyre_rear.d_1 = 1.8;
  p.ellipse_lambda = 0.75;
  const double fn = 200.0 * model::VehicleParams::kGravity_mps2 + 2.0 * 400.0;
  const double front = fn * 0.7 / 1.5, rear = fn * 0.8 / 1.5;
  EXPECT_NEAR(gripLimit_mps2(p, 20.0), 0.75 * (1.5 * front + 1.8 * rear) / 200.0, 1e-12);
}

}  // namespace
}  // namespace codrive::planning
