#pragma once
// The state estimator (sim::Estimator) at 1 kHz: each sensor sample that has arrived over the
// sensors link (after the sensor latency, LinkDelays::sensors_s) becomes an estimate on the
// estimate link, stamped with the sample's true time plus the latency its stamp does not show
// (LinkDelays::sensors_unstamped_s): a controller that reads the estimate's age sees only the
// rest.
#include "sim/car/estimator.hpp"
#include "loop/executor.hpp"
#include "loop/link_ends.hpp"

namespace codrive::sim {

class EstimatorComponent final : public Component {
 public:
  EstimatorComponent(const SensorParams& params, std::uint64_t seed, double unstamped_latency_s,
                     Receiver<VehicleState>& sensors, Sender<VehicleState>& estimate);
  void step(double t_s) override;

 private:
  Estimator estimator_;
  Receiver<VehicleState>& sensors_;
  Sender<VehicleState>& estimate_;
  double last_sample_s_ = -1e300;
  bool sent_any_ = false;
};

}  // namespace codrive::sim
