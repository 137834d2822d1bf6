#pragma once
// What the controllers see instead of the truth. It is fed the true state as the sensors deliver
// it (the sensor latency is the plant -> estimator link's delay, not in here) and reports
//   every signal + Gaussian white noise (1 sigma per SensorParams),
//   v_x, v_y through a first-order low-pass (the lag of a fused velocity estimate),
//   + a slowly drifting bias on v_x and v_y: an Ornstein-Uhlenbeck process with the stated
//     stationary sigma and correlation time, started from its stationary distribution and
//     clamped at 3 sigma (bounded),
//   + constant biases on the yaw rate, v_y and a_x (calibration, misalignment).
// Its time stamp is the measured state's true time plus the latency it cannot see
// (unstamped_latency_s: the sensors' own sampling and filtering, the fusion), i.e. the time of
// its newest measurement as the estimator knows it; 0 stamps the true sample time.
// All random numbers come from one seeded std::mt19937_64, drawn in a fixed order per update,
// so a seed and a sequence of updates give the same estimates. update() does not allocate.
#include <cstdint>
#include <random>

#include "core/signals.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::sim {

class Estimator {
 public:
  /// unstamped_latency_s >= 0: added to each estimate's stamp (LinkDelays::sensors_unstamped_s).
  Estimator(const SensorParams& params, std::uint64_t seed, double unstamped_latency_s = 0.0);

  /// Forget the filter and bias states and restart the random sequence from the seed.
  void reset();
  /// A new (delayed) measurement of the true state; its t_s must not decrease. Returns the
  /// estimate (t_s = when the measured state was true + unstamped_latency_s).
  const VehicleState& update(const VehicleState& measured);
  /// The last estimate (default state before the first update).
  const VehicleState& estimate() const { return estimate_; }
  /// Current velocity biases [m/s].
  double vxBias_mps() const { return bias_vx_mps_; }
  double vyBias_mps() const { return bias_vy_mps_; }

  const SensorParams& params() const { return params_; }
  double unstampedLatency_s() const { return unstamped_latency_s_; }

 private:
  double gauss(double sigma);
  /// One exact Ornstein-Uhlenbeck step over dt_s, clamped at 3 sigma.
  double drift(double bias, double sigma, double dt_s);

  SensorParams params_;
  std::uint64_t seed_;
  double unstamped_latency_s_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  VehicleState estimate_;
  double vx_filtered_mps_ = 0.0, vy_filtered_mps_ = 0.0;
  double bias_vx_mps_ = 0.0, bias_vy_mps_ = 0.0;
  double last_measured_s_ = 0.0;  ///< true time of the previous measurement
  bool started_ = false;
};

}  // namespace codrive::sim
