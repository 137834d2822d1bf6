#include "identify/car_plant.hpp"

namespace codrive::identify {

CarPlant::CarPlant(const sim::CarParams& params, const TorqueConversion& conversion)
    : car_(params), conversion_(conversion) {}

void CarPlant::reset(double vx_mps) { car_.reset(0.0, 0.0, 0.0, vx_mps); }

void CarPlant::step(const ActuatorCommand& cmd, double dt_s) { car_.step(cmd, dt_s); }

LogSample CarPlant::sample() const {
  const sim::CarState& s = car_.state();
  LogSample l;
  l.t_s = car_.time();
  l.vx_mps = s.vx_mps;
  l.vy_mps = s.vy_mps;
  l.r_radps = s.r_radps;
  l.ax_mps2 = car_.outputs().ax_mps2;
  l.ay_mps2 = car_.outputs().ay_mps2;
  l.delta_rad = s.delta_rad;
  l.fm_n = conversion_.motorForce_n(s.motor_torque_nm);
  l.mtv_nm = conversion_.yawMoment_nm(s.motor_torque_nm);
  return l;
}

}  // namespace codrive::identify
