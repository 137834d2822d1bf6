#pragma once
// What the controllers see instead of the truth: the true state delayed by the sensor latency
// plus Gaussian noise drawn from a seeded std::mt19937_64 (reproducible for a given seed and
// record sequence). Noise is drawn when a sample is recorded, so estimate() is a pure read.
#include <cstdint>
#include <random>

#include "core/signals.hpp"
#include "sim/car/car_params.hpp"
#include "sim/car/delay_line.hpp"

namespace codrive::sim {

class Estimator {
 public:
  /// min_record_period_s sizes the latency buffer (records faster than that shorten the delay).
  Estimator(const SensorParams& params, std::uint64_t seed, double min_record_period_s = 1e-4);

  /// Forget the history and restart the noise sequence from the seed.
  void reset();
  /// Called every plant step with the true state (its t_s must not decrease).
  void record(const VehicleState& truth);
  /// The newest measurement at least latency_s old (t_s = when it was measured); before that,
  /// the first recorded measurement.
  VehicleState estimate() const;

  const SensorParams& params() const { return params_; }

 private:
  double gauss(double sigma);

  SensorParams params_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  DelayLine<VehicleState> delayed_;
  bool has_record_ = false;
};

}  // namespace codrive::sim
