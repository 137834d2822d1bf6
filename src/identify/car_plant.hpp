#pragma once
// The four-wheel simulator (sim::Car) as an identification plant; logs its true state and the
// applied motor torques (what a car's logger records from the estimator and the inverters).
#include "identify/plant.hpp"
#include "sim/car/car.hpp"

namespace codrive::identify {

class CarPlant final : public Plant {
 public:
  CarPlant(const sim::CarParams& params, const TorqueConversion& conversion);
  void reset(double vx_mps) override;
  void step(const ActuatorCommand& cmd, double dt_s) override;
  LogSample sample() const override;
  double torqueMax_nm() const override { return car_.params().powertrain.motor_torque_max_nm; }
  double steeringMax_rad() const override { return car_.params().steering.angle_max_rad; }
  double wheelRadius_m() const override { return car_.params().wheels.radius_m; }
  double mass_kg() const override { return car_.params().chassis.mass_kg; }

 private:
  sim::Car car_;
  TorqueConversion conversion_;
};

}  // namespace codrive::identify
