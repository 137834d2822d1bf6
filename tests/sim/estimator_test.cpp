#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/car/car.hpp"
#include "sim/car/estimator.hpp"
#include "sim_test_util.hpp"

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

Recording drive(const SensorParams& sensors, std::uint64_t seed, int steps) {
  Car car(test::defaultCar());
  Estimator est(sensors, seed);
  car.reset(0.0, 0.0, 0.0, 8.0);
  Recording run;
  for (int k = 0; k < steps; ++k) {
    car.step(wiggle(k));
    est.record(car.truth());
    run.truth.push_back(car.truth());
    run.estimate.push_back(est.estimate());
  }
  return run;
}

bool same(const VehicleState& a, const VehicleState& b) {
  return a.t_s == b.t_s && a.x_m == b.x_m && a.y_m == b.y_m && a.psi_rad == b.psi_rad &&
         a.vx_mps == b.vx_mps && a.vy_mps == b.vy_mps && a.r_radps == b.r_radps &&
         a.ax_mps2 == b.ax_mps2 && a.ay_mps2 == b.ay_mps2 && a.delta_rad == b.delta_rad &&
         a.ddelta_radps == b.ddelta_radps && a.omega_radps == b.omega_radps;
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

TEST(Estimator, NoiseOffGivesTheTruthDelayedByTheLatency) {
  SensorParams sensors = test::defaultCar().sensors;
  sensors.noise_enabled = false;
  sensors.latency_s = 0.015;
  const Recording run = drive(sensors, 7, 2000);
  const int lag = 15;
  for (std::size_t k = 0; k < run.truth.size(); ++k) {
    const VehicleState& expected = run.truth[k >= lag ? k - lag : 0];
    ASSERT_TRUE(same(run.estimate[k], expected)) << k;
  }
}

TEST(Estimator, NoiseHasTheConfiguredSpread) {
  SensorParams sensors = test::defaultCar().sensors;
  sensors.latency_s = 0.0;
  Estimator est(sensors, 1);
  VehicleState truth;
  double sum = 0.0;
  double sum_sq = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    truth.t_s = k * 1e-3;
    est.record(truth);
    const double e = est.estimate().vx_mps;
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * sensors.noise_vel_mps / std::sqrt(n));
  EXPECT_NEAR(sigma, sensors.noise_vel_mps, 0.03 * sensors.noise_vel_mps);
}

TEST(Estimator, ResetReplaysTheSameNoise) {
  const SensorParams& sensors = test::defaultCar().sensors;
  Estimator est(sensors, 99);
  VehicleState truth;
  std::vector<double> first;
  for (int k = 0; k < 100; ++k) {
    truth.t_s = k * 1e-3;
    est.record(truth);
    first.push_back(est.estimate().x_m);
  }
  est.reset();
  for (int k = 0; k < 100; ++k) {
    truth.t_s = k * 1e-3;
    est.record(truth);
    EXPECT_EQ(est.estimate().x_m, first[k]) << k;
  }
}

}  // namespace
}  // namespace codrive::sim
