#include "identify/car_plant.hpp"

namespace codrive::identify {
namespace {

sim::SensorParams withNoise(sim::SensorParams p, bool noise) {
  p.noise_enabled = noise;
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
    : car_(params),
      conversion_(conversion),
      estimator_(withNoise(params.sensors, estimator.noise), estimator.seed, estimator.unstamped_s),
      sensors_(estimator.sensors_s, 1e-3, VehicleState{}) {}

void CarPlant::reset(double vx_mps) {
  car_.reset(0.0, 0.0, 0.0, vx_mps);
  estimator_.reset();
  VehicleState now = car_.truth();
  now.t_s = 0.0;
  sensors_.reset(now);  // the car was rolling like this before the log starts
  sensors_.push(0.0, now);
  last_sample_s_ = -1e300;
  estimator_.update(sensors_.output());
}

void CarPlant::step(const ActuatorCommand& cmd, double dt_s) {
  car_.step(cmd, dt_s);
  VehicleState now = car_.truth();
  now.t_s = car_.time();
  sensors_.push(now.t_s, now);
  const double sampled_s = sensors_.outputTime_s();
  if (sampled_s > last_sample_s_) {
    last_sample_s_ = sampled_s;
    estimator_.update(sensors_.output());  // stamped as the estimator believes
  }
}

LogSample CarPlant::measured() const { return sampleOf(estimator_.estimate()); }

LogSample CarPlant::truth() const {
  VehicleState s = car_.truth();
  s.t_s = car_.time();
  LogSample l = sampleOf(s);
  l.fm_n = conversion_.motorForce_n(car_.state().motor_torque_nm);
  l.mtv_nm = conversion_.yawMoment_nm(car_.state().motor_torque_nm);
  return l;
}

}  // namespace codrive::identify
