// The estimator: white noise of the configured spread, a lagging velocity estimate, slowly
// drifting bounded velocity biases, reproducible for a seed; the truth itself with noise off;
// its stamp late by the latency it cannot see.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/car/car.hpp"
#include "sim/car/estimator.hpp"
#include "support/sim_test_util.hpp"

namespace codrive::sim {
namespace {

ActuatorCommand wiggle(int k) {
  ActuatorCommand cmd;
  cmd.steering_rad = 0.15 * std::sin(3.0 * k * 1e-3);
  cmd.torque_nm.fill(120.0 + 80.0 * std::sin(1.3 * k * 1e-3));
  return cmd;
}

struct Recording {
  std::vector<VehicleState> truth;
  std::vector<VehicleState> estimate;
};

Recording drive(const SensorParams& sensors, std::uint64_t seed, int steps, double unstamped_s = 0.0) {
  Car car(test::defaultCar());
  Estimator est(sensors, seed, unstamped_s);
  car.reset(0.0, 0.0, 0.0, 8.0);
  Recording run;
  for (int k = 0; k < steps; ++k) {
    car.step(wiggle(k));
    run.truth.push_back(car.truth());
    run.estimate.push_back(est.update(car.truth()));
  }
  return run;
}

bool same(const VehicleState& a, const VehicleState& b) {
  return a.t_s == b.t_s && a.x_m == b.x_m && a.y_m == b.y_m && a.psi_rad == b.psi_rad &&
         a.vx_mps == b.vx_mps && a.vy_mps == b.vy_mps && a.r_radps == b.r_radps &&
         a.ax_mps2 == b.ax_mps2 && a.ay_mps2 == b.ay_mps2 && a.delta_rad == b.delta_rad &&
         a.ddelta_radps == b.ddelta_radps && a.omega_radps == b.omega_radps;
}

/// White noise only: no velocity filter, no bias.
SensorParams whiteOnly() {
  SensorParams s = test::defaultCar().sensors;
  s.velocity_filter_time_s = 0.0;
  s.vx_bias_sigma_mps = 0.0;
  s.vy_bias_sigma_mps = 0.0;
  return s;
}

TEST(Estimator, SameSeedGivesIdenticalTrajectories) {
  const SensorParams& sensors = test::defaultCar().sensors;
  const Recording a = drive(sensors, 42, 3000);
  const Recording b = drive(sensors, 42, 3000);
  for (std::size_t k = 0; k < a.truth.size(); ++k) {
    ASSERT_TRUE(same(a.truth[k], b.truth[k])) << k;
    ASSERT_TRUE(same(a.estimate[k], b.estimate[k])) << k;
  }
  const Recording c = drive(sensors, 43, 3000);
  EXPECT_FALSE(same(a.estimate.back(), c.estimate.back()));
  EXPECT_TRUE(same(a.truth.back(), c.truth.back()));  // the seed only touches the sensors
}

TEST(Estimator, TheStampAddsTheLatencyItCannotSeeAndNothingElse) {
  for (const bool noise : {true, false}) {
    SensorParams sensors = test::defaultCar().sensors;
    sensors.noise_enabled = noise;
    const Recording a = drive(sensors, 42, 3000);
    const Recording b = drive(sensors, 42, 3000, 0.005);
    for (std::size_t k = 0; k < a.truth.size(); ++k) {
      VehicleState later = a.estimate[k];
      later.t_s += 0.005;
      ASSERT_TRUE(same(later, b.estimate[k])) << k << (noise ? " noise on" : " noise off");
      EXPECT_NEAR(b.estimate[k].t_s - a.truth[k].t_s, 0.005, 1e-12);
    }
  }
}

TEST(Estimator, NoiseOffGivesTheTruth) {
  SensorParams sensors = test::defaultCar().sensors;
  sensors.noise_enabled = false;
  const Recording run = drive(sensors, 7, 2000);
  for (std::size_t k = 0; k < run.truth.size(); ++k) ASSERT_TRUE(same(run.estimate[k], run.truth[k])) << k;
}

TEST(Estimator, NoiseHasTheConfiguredSpread) {
  const SensorParams sensors = whiteOnly();
  Estimator est(sensors, 1);
  VehicleState truth;
  double sum = 0.0;
  double sum_sq = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    truth.t_s = k * 1e-3;
    const double e = est.update(truth).vx_mps;
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * sensors.noise_vel_mps / std::sqrt(n));
  EXPECT_NEAR(sigma, sensors.noise_vel_mps, 0.03 * sensors.noise_vel_mps);
}

TEST(Estimator, VelocityLagsByTheFilterTimeConstant) {
  SensorParams sensors = test::defaultCar().sensors;
  sensors.noise_vel_mps = 0.0;
  sensors.vx_bias_sigma_mps = 0.0;
  sensors.vy_bias_sigma_mps = 0.0;
  Estimator est(sensors, 3);
  VehicleState truth;
  est.update(truth);
  // a 1 m/s step in v_y: after one time constant the estimate has 1 - 1/e of it
  truth.vy_mps = 1.0;
  const double tau = sensors.velocity_filter_time_s;
  const int steps = static_cast<int>(std::lround(tau / 1e-3));
  double vy = 0.0;
  for (int k = 1; k <= steps; ++k) {
    truth.t_s = k * 1e-3;
    vy = est.update(truth).vy_mps;
  }
  EXPECT_NEAR(vy, 1.0 - std::exp(-1.0), 1e-9);
}

TEST(Estimator, VelocityBiasDriftsSlowlyWithTheStatedSigmaAndStaysBounded) {
  SensorParams sensors = test::defaultCar().sensors;
  Estimator est(sensors, 11);
  VehicleState truth;
  const double dt = 1e-3, sigma = sensors.vy_bias_sigma_mps, tau = sensors.bias_correlation_time_s;
  std::vector<double> bias;
  const int n = static_cast<int>(400.0 * tau / dt);  // 400 correlation times
  bias.reserve(n);
  for (int k = 0; k < n; ++k) {
    truth.t_s = k * dt;
    est.update(truth);
    bias.push_back(est.vyBias_mps());
    ASSERT_LE(std::abs(est.vyBias_mps()), 3.0 * sigma + 1e-12) << k;
  }
  double sum = 0.0, sum_sq = 0.0;
  for (double b : bias) {
    sum += b;
    sum_sq += b * b;
  }
  const double mean = sum / n;
  const double spread = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(spread, sigma, 0.15 * sigma);  // ~400 independent samples of the process
  // slow: over 0.1 s it hardly moves, over many correlation times it decorrelates
  const int short_lag = static_cast<int>(0.1 / dt), long_lag = static_cast<int>(3.0 * tau / dt);
  double c0 = 0.0, c_short = 0.0, c_long = 0.0;
  for (int k = 0; k + long_lag < n; ++k) {
    c0 += (bias[k] - mean) * (bias[k] - mean);
    c_short += (bias[k] - mean) * (bias[k + short_lag] - mean);
    c_long += (bias[k] - mean) * (bias[k + long_lag] - mean);
  }
  EXPECT_GT(c_short / c0, 0.97);  // exp(-0.1 / tau)
  EXPECT_LT(std::abs(c_long / c0), 0.25);  // exp(-3) = 0.05 plus sampling scatter
}

TEST(Estimator, ResetReplaysTheSameNoise) {
  const SensorParams& sensors = test::defaultCar().sensors;
  Estimator est(sensors, 99);
  VehicleState truth;
  std::vector<double> first;
  for (int k = 0; k < 100; ++k) {
    truth.t_s = k * 1e-3;
    first.push_back(est.update(truth).vy_mps);
  }
  est.reset();
  for (int k = 0; k < 100; ++k) {
    truth.t_s = k * 1e-3;
    EXPECT_EQ(est.update(truth).vy_mps, first[k]) << k;
  }
}

TEST(Estimator, ConstantBiasesShiftYawRateLateralVelocityAndAx) {
  SensorParams quiet = test::defaultCar().sensors;
  EXPECT_EQ(quiet.yaw_rate_bias_radps, 0.0);  // none on the bundled car
  EXPECT_EQ(quiet.vy_bias_mps, 0.0);
  EXPECT_EQ(quiet.ax_bias_mps2, 0.0);
  for (double* sigma : {&quiet.noise_pos_m, &quiet.noise_yaw_rad, &quiet.noise_vel_mps, &quiet.noise_yaw_rate_radps,
                        &quiet.noise_acc_mps2, &quiet.noise_delta_rad, &quiet.noise_ddelta_radps,
                        &quiet.noise_omega_radps, &quiet.vx_bias_sigma_mps, &quiet.vy_bias_sigma_mps})
    *sigma = 0.0;
  quiet.velocity_filter_time_s = 0.0;
  SensorParams biased = quiet;
  biased.yaw_rate_bias_radps = 0.004;
  biased.vy_bias_mps = -0.05;
  biased.ax_bias_mps2 = 0.12;
  const Recording a = drive(quiet, 3, 500), b = drive(biased, 3, 500);
  for (std::size_t k = 0; k < a.truth.size(); ++k) {
    ASSERT_TRUE(same(a.estimate[k], a.truth[k])) << k;  // no noise, no bias: the truth
    EXPECT_NEAR(b.estimate[k].r_radps, b.truth[k].r_radps + 0.004, 1e-12) << k;
    EXPECT_NEAR(b.estimate[k].vy_mps, b.truth[k].vy_mps - 0.05, 1e-12) << k;
    EXPECT_NEAR(b.estimate[k].ax_mps2, b.truth[k].ax_mps2 + 0.12, 1e-12) << k;
    EXPECT_EQ(b.estimate[k].vx_mps, b.truth[k].vx_mps) << k;
    EXPECT_EQ(b.estimate[k].ay_mps2, b.truth[k].ay_mps2) << k;
    EXPECT_EQ(b.estimate[k].psi_rad, b.truth[k].psi_rad) << k;
  }
  // with the noise off the estimate is the truth: no bias either
  biased.noise_enabled = false;
  const Recording off = drive(biased, 3, 200);
  for (std::size_t k = 0; k < off.truth.size(); ++k) ASSERT_TRUE(same(off.estimate[k], off.truth[k])) << k;
}

}  // namespace
}  // namespace codrive::sim
