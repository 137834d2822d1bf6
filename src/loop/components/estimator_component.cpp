#include "loop/components/estimator_component.hpp"

namespace codrive::sim {

EstimatorComponent::EstimatorComponent(const SensorParams& params, std::uint64_t seed, double unstamped_latency_s,
                                       Link<VehicleState>& sensors, Link<VehicleState>& estimate)
    : estimator_(params, seed, unstamped_latency_s), sensors_(sensors), estimate_(estimate) {}

void EstimatorComponent::step(double t_s) {
  const VehicleState* sample = sensors_.receive(t_s);
  if (!sample) return;
  // a new sample -> a new estimate; before the first has arrived, the state before the start
  // is estimated once (the car was standing there)
  if (sample->t_s > last_sample_s_ || estimate_.sentCount() == 0) {
    last_sample_s_ = sample->t_s;
    estimate_.send(t_s, estimator_.update(*sample));
  }
}

}  // namespace codrive::sim
