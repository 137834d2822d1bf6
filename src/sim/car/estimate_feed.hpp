#pragma once
// The car's state as its computer has it in an open-loop manoeuvre, as in the closed loop: each
// step's true state reaches the estimator after the sensor latency (delays.sensors_s), and the
// estimator (the vehicle file's sensors: noise, velocity lag, bias) makes it the estimate,
// stamped with the true sample time plus the latency it cannot see
// (delays.sensors_unstamped_s). Fixed-size: update() does not allocate.
#include <cstdint>

#include "core/signals.hpp"
#include "sim/car/car.hpp"
#include "sim/car/car_params.hpp"
#include "sim/car/delay_line.hpp"
#include "sim/car/estimator.hpp"

namespace codrive::sim {

class EstimateFeed {
 public:
  /// period_s: the car's step (the spacing of the samples).
  EstimateFeed(const CarParams& params, std::uint64_t seed, double period_s);
  /// The car where it starts: estimated once (it stood or rolled there before).
  void start(const Car& car);
  /// After each car step: its true state is sampled; returns the newest estimate.
  const VehicleState& update(const Car& car);
  const VehicleState& estimate() const { return estimator_.estimate(); }

 private:
  DelayLine<VehicleState> sensors_;
  Estimator estimator_;
  double last_sample_s_ = -1e300;
};

}  // namespace codrive::sim
