#pragma once
// The four-wheel simulator (sim::Car) as an identification plant, with the car's state
// estimator in the loop as the closed loop has it (sim::EstimateFeed: the sensor latency, the
// estimator's noise, lag and bias, its stamp missing the unstamped part of the latency). Noise
// off: the estimate is the delayed truth.
#include <cstdint>

#include "identify/plant.hpp"
#include "sim/car/car.hpp"
#include "sim/car/estimate_feed.hpp"

namespace codrive::identify {

struct EstimatorSetup {
  bool noise = true;
  std::uint64_t seed = 1;
};

class CarPlant final : public Plant {
 public:
  CarPlant(const sim::CarParams& params, const TorqueConversion& conversion, const EstimatorSetup& estimator = {});
  void reset(double vx_mps) override;
  void step(const ActuatorCommand& cmd, double dt_s) override;
  LogSample measured() const override;
  LogSample truth() const override;
  double time_s() const override { return car_.time(); }
  double torqueMax_nm() const override { return car_.params().powertrain.motor_torque_max_nm; }
  double steeringMax_rad() const override { return car_.params().steering.angle_max_rad; }
  double wheelRadius_m() const override { return car_.params().wheels.radius_m; }
  const TorqueConversion& conversion() const override { return conversion_; }
  double mass_kg() const override { return car_.params().chassis.mass_kg; }

 private:
  sim::Car car_;
  TorqueConversion conversion_;
  sim::EstimateFeed estimate_;
};

}  // namespace codrive::identify
