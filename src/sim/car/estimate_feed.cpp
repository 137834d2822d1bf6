#include "sim/car/estimate_feed.hpp"

namespace codrive::sim {

EstimateFeed::EstimateFeed(const CarParams& params, std::uint64_t seed, double period_s)
    : sensors_(params.delays.sensors_s, period_s, VehicleState{}),
      estimator_(params.sensors, seed, params.delays.sensors_unstamped_s) {}

void EstimateFeed::start(const Car& car) {
  estimator_.reset();
  const VehicleState truth = car.truth();
  sensors_.reset(truth);
  last_sample_s_ = truth.t_s;
  estimator_.update(truth);
}

const VehicleState& EstimateFeed::update(const Car& car) {
  sensors_.push(car.time(), car.truth());
  const VehicleState& sample = sensors_.output();
  if (sample.t_s > last_sample_s_) {  // a new sample has arrived
    last_sample_s_ = sample.t_s;
    estimator_.update(sample);
  }
  return estimator_.estimate();
}

}  // namespace codrive::sim
