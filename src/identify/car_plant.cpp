#include "identify/car_plant.hpp"

#include "sim/car/brake_blend.hpp"

namespace codrive::identify {
namespace {

constexpr double kStep_s = 1e-3;  // the manoeuvres' step

sim::CarParams withNoise(sim::CarParams p, bool noise) {
  p.sensors.noise_enabled = noise;
  return p;
}

LogSample sampleOf(const VehicleState& s) {
  LogSample l;
  l.t_s = s.t_s;
  l.vx_mps = s.vx_mps;
  l.vy_mps = s.vy_mps;
  l.r_radps = s.r_radps;
  l.ax_mps2 = s.ax_mps2;
  l.ay_mps2 = s.ay_mps2;
  l.delta_rad = s.delta_rad;
  return l;
}

}  // namespace

CarPlant::CarPlant(const sim::CarParams& params, const TorqueConversion& conversion, const EstimatorSetup& estimator)
    : car_(params), conversion_(conversion), estimate_(withNoise(params, estimator.noise), estimator.seed, kStep_s) {}

void CarPlant::reset(double vx_mps) {
  car_.reset(0.0, 0.0, 0.0, vx_mps);
  estimate_.start(car_);  // the car was rolling like this before the log starts
}

void CarPlant::step(const ActuatorCommand& cmd, double dt_s) {
  car_.step(cmd, dt_s);
  estimate_.update(car_);
}

LogSample CarPlant::measured() const { return sampleOf(estimate_.estimate()); }

LogSample CarPlant::truth() const {
  LogSample l = sampleOf(car_.truth());
  // at the wheels: the friction brakes' part of a braking request included
  const sim::CarState& c = car_.state();
  const WheelArray torque_nm = sim::wheelTorque_nm(c.motor_torque_nm, c.brake_torque_nm, c.omega_radps);
  l.fm_n = conversion_.motorForce_n(torque_nm);
  l.mtv_nm = conversion_.yawMoment_nm(torque_nm);
  return l;
}

}  // namespace codrive::identify
