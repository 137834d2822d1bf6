#pragma once
// The state estimator (sim::Estimator) at 1 kHz: each sensor sample that has arrived over the
// sensors link (after the sensor latency) becomes an estimate on the estimate link.
#include "sim/car/estimator.hpp"
#include "sim/closed_loop/executor.hpp"
#include "sim/closed_loop/link.hpp"

namespace codrive::sim {

class EstimatorComponent final : public Component {
 public:
  EstimatorComponent(const SensorParams& params, std::uint64_t seed, Link<VehicleState>& sensors,
                     Link<VehicleState>& estimate);
  void step(double t_s) override;

 private:
  Estimator estimator_;
  Link<VehicleState>& sensors_;
  Link<VehicleState>& estimate_;
  double last_sample_s_ = -1e300;
};

}  // namespace codrive::sim
