// log.csv as a car records it: its unprefixed columns are what the car's computer had, the
// estimate stamped t_est_s, which lags the computer's clock by the latency the stamp shows; the
// plant's truth is in the true_ columns. With the sensor noise off the estimate is exactly the
// truth of the time it holds (its stamp less the latency it cannot see); with it on they differ
// by the estimator's noise and bias.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/bundled_race.hpp"
#include "loop/closed_loop.hpp"

namespace codrive::sim {
namespace {

const std::string kRecordedVehicleFile = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";

// 9 ms of sensor latency of which 4 ms the stamp does not show: the estimate of a row holds the
// truth of two rows (10 ms) before it, the newest estimate being one base tick old at the row
constexpr double kSensors_s = 0.009;
constexpr double kUnstamped_s = 0.004;
constexpr int kRowsBack = 2;

RunSummary driveRecorded(bool noise) {
  RaceInputs in = testing::bundledRaceInputs();
  in.vehicle = model::loadVehicleParams(kRecordedVehicleFile);
  RaceSetup race = testing::preparedWithoutDeadline(in);
  CarParams car = loadCarParams(kRecordedVehicleFile);
  car.delays.sensors_s = kSensors_s;
  car.delays.sensors_unstamped_s = kUnstamped_s;
  LoopOptions opt;
  opt.laps = 1;
  opt.noise = noise;
  opt.max_time_s = 8.0;
  return runOnCar(race, testing::carInputsWith(car), opt);
}

/// The rows whose estimate's true time is the time of the row kRowsBack before (all but the
/// first few): pairs (row, that earlier row).
std::vector<std::pair<const LogRow*, const LogRow*>> alignedRows(const RunSummary& s) {
  std::vector<std::pair<const LogRow*, const LogRow*>> rows;
  for (std::size_t k = kRowsBack; k < s.log.size(); ++k) {
    const LogRow& r = s.log[k];
    // t_est_s lags t_s by the visible latency, within the tick since the newest estimate
    EXPECT_NEAR(r.t_s - r.t_est_s, kSensors_s - kUnstamped_s + 0.5e-3, 0.5e-3 + 1e-9) << r.t_s;
    if (r.t_s < 0.1) continue;
    const LogRow& earlier = s.log[k - kRowsBack];
    EXPECT_NEAR(r.t_est_s - kUnstamped_s, earlier.t_s, 1e-9) << r.t_s;
    rows.emplace_back(&r, &earlier);
  }
  return rows;
}

TEST(LogAsRecorded, WithoutNoiseTheMeasuredColumnsAreTheTruthOfTheTimeTheyHold) {
  const RunSummary s = driveRecorded(false);
  const auto rows = alignedRows(s);
  ASSERT_GT(rows.size(), 1400u);
  int moving = 0;
  for (const auto& [r, then] : rows) {
    const LogTruth& q = then->truth;
    ASSERT_EQ(r->x_m, q.x_m) << r->t_s;
    ASSERT_EQ(r->y_m, q.y_m) << r->t_s;
    ASSERT_EQ(r->psi_rad, q.psi_rad) << r->t_s;
    ASSERT_EQ(r->vx_mps, q.vx_mps) << r->t_s;
    ASSERT_EQ(r->vy_mps, q.vy_mps) << r->t_s;
    ASSERT_EQ(r->r_radps, q.r_radps) << r->t_s;
    ASSERT_EQ(r->ax_mps2, q.ax_mps2) << r->t_s;
    ASSERT_EQ(r->ay_mps2, q.ay_mps2) << r->t_s;
    ASSERT_EQ(r->delta_rad, q.delta_rad) << r->t_s;
    // the car's own projection onto the track, and the lap monitor's of the truth
    ASSERT_NEAR(r->s_m, q.s_m, 1e-6) << r->t_s;
    ASSERT_NEAR(r->n_m, q.n_m, 1e-6) << r->t_s;
    ASSERT_NEAR(r->mu_rad, q.mu_rad, 1e-6) << r->t_s;
    if (q.vx_mps > 5.0) {
      ++moving;
      // the traction control's slip of a rear wheel (no steering, the same geometry) against the
      // plant's, one step apart (the plant's is of the state its step started from)
      EXPECT_NEAR(r->slip_rl_1, q.slip_ratio_1[kRL], 0.02) << r->t_s;
      EXPECT_NEAR(r->slip_rr_1, q.slip_ratio_1[kRR], 0.02) << r->t_s;
    }
  }
  EXPECT_GT(moving, 1000);
  // the torques at the wheels follow those sent, after the bus and the motors' current loop
  double sent = 0.0, applied = 0.0;
  for (const LogRow& r : s.log) {
    sent += r.torque_fl_nm + r.torque_fr_nm + r.torque_rl_nm + r.torque_rr_nm;
    for (double t : r.truth.torque_nm) applied += t;
  }
  EXPECT_NEAR(applied, sent, 0.1 * std::abs(sent));
}

struct Spread {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  void add(double d) {
    sum += d;
    sum2 += d * d;
    ++n;
  }
  double mean() const { return sum / n; }
  double sigma() const { return std::sqrt(std::max(0.0, sum2 / n - mean() * mean())); }
};

TEST(LogAsRecorded, WithNoiseTheMeasuredColumnsDifferFromTheTruthByTheEstimatorsErrors) {
  const RunSummary s = driveRecorded(true);
  const SensorParams sensors = loadCarParams(kRecordedVehicleFile).sensors;
  const auto rows = alignedRows(s);
  ASSERT_GT(rows.size(), 1400u);
  Spread x, psi, r, delta, ax, vx, vy;
  for (const auto& [row, then] : rows) {
    const LogTruth& q = then->truth;
    x.add(row->x_m - q.x_m);
    psi.add(std::remainder(row->psi_rad - q.psi_rad, 2.0 * M_PI));
    r.add(row->r_radps - q.r_radps);
    delta.add(row->delta_rad - q.delta_rad);
    ax.add(row->ax_mps2 - q.ax_mps2);
    vx.add(row->vx_mps - q.vx_mps);
    vy.add(row->vy_mps - q.vy_mps);
  }
  // white noise of the configured spread on the pose, yaw rate, steering angle and IMU
  EXPECT_NEAR(x.sigma(), sensors.noise_pos_m, 0.15 * sensors.noise_pos_m);
  EXPECT_NEAR(psi.sigma(), sensors.noise_yaw_rad, 0.15 * sensors.noise_yaw_rad);
  EXPECT_NEAR(r.sigma(), sensors.noise_yaw_rate_radps, 0.15 * sensors.noise_yaw_rate_radps);
  EXPECT_NEAR(delta.sigma(), sensors.noise_delta_rad, 0.15 * sensors.noise_delta_rad);
  EXPECT_NEAR(ax.sigma(), sensors.noise_acc_mps2, 0.15 * sensors.noise_acc_mps2);
  for (const Spread* w : {&x, &psi, &r, &delta, &ax}) EXPECT_LT(std::abs(w->mean()), 0.2 * w->sigma());
  // the velocities: filtered noise, the filter's lag behind the accelerating car, a bounded bias
  EXPECT_GT(vx.sigma(), 0.0);
  EXPECT_LT(std::abs(vx.mean()), 3.0 * sensors.vx_bias_sigma_mps + 0.1);
  EXPECT_GT(vy.sigma(), 0.0);
  EXPECT_LT(std::abs(vy.mean()), 3.0 * sensors.vy_bias_sigma_mps + 0.05);
}

}  // namespace
}  // namespace codrive::sim
