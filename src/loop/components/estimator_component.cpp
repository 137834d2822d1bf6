#include "loop/components/estimator_component.hpp"

namespace codrive::sim {

EstimatorComponent::EstimatorComponent(const SensorParams& params, std::uint64_t seed, double unstamped_latency_s,
                                       Receiver<VehicleState>& sensors, Sender<VehicleState>& estimate)
    : estimator_(params, seed, unstamped_latency_s), sensors_(sensors), estimate_(estimate) {}

void EstimatorComponent::step(double t_s) {
  const VehicleState* sample = sensors_.receive(t_s);
  if (!sample) return;
  // a new sample -> a new estimate; before the first has arrived, the state before the start
  // is estimated once (the car was standing there)
  if (sample->t_s > last_sample_s_ || !sent_any_) {
    last_sample_s_ = sample->t_s;
    sent_any_ = true;
    estimate_.send(t_s, estimator_.update(*sample));
  }
}

}  // namespace codrive::sim
