#pragma once
// The four-wheel simulator (sim::Car) as an identification plant, with the car's state
// estimator in the loop as the closed loop has it: the true state reaches the estimator after
// the sensor latency (sensors_s) and is reported with its noise, lag and bias, stamped with
// the time the estimator believes the measurement was taken (the true time plus the latency
// the stamp cannot see, unstamped_s). Noise off: the estimate is the delayed truth.
#include <cstdint>

#include "identify/plant.hpp"
#include "sim/car/car.hpp"
#include "sim/car/delay_line.hpp"
#include "sim/car/estimator.hpp"

namespace codrive::identify {

struct EstimatorSetup {
  bool noise = true;
  std::uint64_t seed = 1;
  double sensors_s = 0.01;     ///< the plant -> estimate latency
  double unstamped_s = 0.005;  ///< the part of it the estimate's stamp does not see
  /// The plant's own latencies (its sim.delays), with this noise and seed.
  static EstimatorSetup of(const sim::CarParams& car, bool noise = true, std::uint64_t seed = 1) {
    return {noise, seed, car.delays.sensors_s, car.delays.sensors_unstamped_s};
  }
};

class CarPlant final : public Plant {
 public:
  CarPlant(const sim::CarParams& params, const TorqueConversion& conversion, const EstimatorSetup& estimator);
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
  sim::Estimator estimator_;
  sim::DelayLine<VehicleState> sensors_;
  double last_sample_s_ = -1e300;
};

}  // namespace codrive::identify
