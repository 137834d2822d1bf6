// The online steering-lag estimate: pure delays and a dead time behind a second-order servo are
// found, a steering that does not move leaves the configured lag, bad settings are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "control/steering_lag_estimator.hpp"
#include "core/error.hpp"

namespace codrive::control {
namespace {

constexpr double kLlcPeriod_s = 0.005;
constexpr double kSensorPeriod_s = 0.001;

SteeringLagEstimatorParams shippedParams() {
  SteeringLagEstimatorParams p;  // config/llc.yaml, full:
  p.min_s = 0.02;
  p.max_s = 0.12;
  p.step_s = 0.005;
  p.forgetting_time_s = 10.0;
  p.min_contrast_1 = 1.0;
  p.min_spread_rad = 0.005;
  p.configured_s = 0.05;
  return p;
}

/// A race-like steering command: corners of a few tenths of a second, both ways.
double command_rad(double t_s) { return 0.15 * std::sin(2.0 * M_PI * 0.7 * t_s) + 0.05 * std::sin(2.0 * M_PI * 2.3 * t_s); }

/// Drives the estimator for `duration_s` with a steering actuator of `dead_time_s` followed by a
/// second-order response (omega_n, zeta; omega_n <= 0: none), measured at 1 kHz `age_s` late.
SteeringLagEstimator run(double dead_time_s, double omega_n, double zeta, double duration_s, double age_s = 0.01,
                         double amplitude = 1.0) {
  SteeringLagEstimator est(shippedParams());
  std::deque<std::pair<double, double>> sent;  // (arrival time at the actuator, command)
  double held = 0.0, angle = 0.0, rate = 0.0;
  std::deque<std::pair<double, double>> measured;  // (measurement time, angle)
  for (int i = 0; i * kSensorPeriod_s < duration_s; ++i) {
    const double t = i * kSensorPeriod_s;
    if (i % 5 == 0) {  // the LLC: read the latest measurement, command
      while (!measured.empty() && measured.front().first <= t - age_s) {
        est.observe(measured.front().first, measured.front().second);
        measured.pop_front();
      }
      const double cmd = amplitude * command_rad(t);
      est.recordCommand(t, cmd);
      sent.emplace_back(t + dead_time_s, cmd);
    }
    while (!sent.empty() && sent.front().first <= t + 1e-12) {
      held = sent.front().second;
      sent.pop_front();
    }
    if (omega_n > 0.0) {  // semi-implicit Euler of angle'' = w^2 (held - angle) - 2 zeta w angle'
      rate += kSensorPeriod_s * (omega_n * omega_n * (held - angle) - 2.0 * zeta * omega_n * rate);
      angle += kSensorPeriod_s * rate;
    } else {
      angle = held;
    }
    measured.emplace_back(t, angle);
  }
  return est;
}

TEST(SteeringLagEstimator, FindsAPureDelay) {
  for (double lag : {0.03, 0.047, 0.08}) {
    const SteeringLagEstimator est = run(lag, 0.0, 0.0, 6.0);
    EXPECT_TRUE(est.converged());
    EXPECT_NEAR(est.lag_s(), lag, 0.003) << "pure delay " << lag;
  }
}

TEST(SteeringLagEstimator, FindsDeadTimePlusTheServosGroupDelay) {
  // the shipped servo: 50 rad/s, zeta 0.8: group delay at low frequency 2 zeta / omega = 32 ms
  for (double dead : {0.01, 0.02, 0.05}) {
    const SteeringLagEstimator est = run(dead, 50.0, 0.8, 6.0);
    EXPECT_TRUE(est.converged());
    EXPECT_NEAR(est.lag_s(), dead + 0.032, 0.006) << "dead time " << dead;
  }
  // 30 ms more dead time: 30 ms more lag, whatever the servo
  EXPECT_NEAR(run(0.05, 50.0, 0.8, 6.0).lag_s() - run(0.02, 50.0, 0.8, 6.0).lag_s(), 0.03, 0.003);
}

TEST(SteeringLagEstimator, TheMeasurementsAgeDoesNotCount) {
  // the measurement's own time stamp is used, so a late estimate gives the same lag
  EXPECT_NEAR(run(0.03, 0.0, 0.0, 6.0, 0.025).lag_s(), 0.03, 0.003);
}

TEST(SteeringLagEstimator, KeepsTheConfiguredLagWhileTheSteeringStandsStill) {
  const SteeringLagEstimator est = run(0.08, 50.0, 0.8, 6.0, 0.01, 0.0);
  EXPECT_FALSE(est.converged());
  EXPECT_DOUBLE_EQ(est.lag_s(), 0.05);
}

TEST(SteeringLagEstimator, IgnoresNonFiniteAndOutOfOrderSamples) {
  SteeringLagEstimator est(shippedParams());
  est.recordCommand(0.0, 0.1);
  est.recordCommand(NAN, 0.1);
  est.observe(NAN, 0.0);
  est.observe(1.0, INFINITY);
  EXPECT_DOUBLE_EQ(est.lag_s(), 0.05);
  EXPECT_FALSE(est.converged());
}

TEST(SteeringLagEstimator, RefusesAnEmptyOrHugeGrid) {
  SteeringLagEstimatorParams p = shippedParams();
  p.max_s = p.min_s;
  EXPECT_THROW(SteeringLagEstimator{p}, InputError);
  p = shippedParams();
  p.step_s = 1e-4;
  EXPECT_THROW(SteeringLagEstimator{p}, InputError);
  p = shippedParams();
  p.forgetting_time_s = NAN;
  EXPECT_THROW(SteeringLagEstimator{p}, InputError);
}

}  // namespace
}  // namespace codrive::control
