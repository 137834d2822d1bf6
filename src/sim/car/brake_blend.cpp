#include "sim/car/brake_blend.hpp"

#include <cmath>

namespace codrive::sim {

double regenShare(const WheelArray& torque_nm, const WheelArray& omega_radps, double charge_power_max_w) {
  double regen_w = 0.0, drive_w = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double p = torque_nm[i] * omega_radps[i];
    (p < 0.0 ? regen_w : drive_w) += std::abs(p);
  }
  if (regen_w - drive_w <= charge_power_max_w) return 1.0;
  // the driving motors draw their part of the regeneration on the bus; the cells take the rest
  return (charge_power_max_w + drive_w) / regen_w;
}

WheelArray wheelTorque_nm(const WheelArray& motor_torque_nm, const WheelArray& brake_torque_nm,
                          const WheelArray& omega_radps) {
  WheelArray t = motor_torque_nm;
  for (int i = 0; i < 4; ++i)
    if (omega_radps[i] != 0.0) t[i] -= std::copysign(brake_torque_nm[i], omega_radps[i]);
  return t;
}

BrakeBlend::BrakeBlend(double charge_power_max_w, double hydraulic_time_constant_s)
    : charge_power_max_w_(charge_power_max_w), time_constant_s_(hydraulic_time_constant_s) {}

void BrakeBlend::reset() { friction_torque_nm_.fill(0.0); }

WheelArray BrakeBlend::step(const WheelArray& motor_torque_nm, const WheelArray& omega_radps, double dt_s) {
  const double share = regenShare(motor_torque_nm, omega_radps, charge_power_max_w_);
  const double follow = 1.0 - std::exp(-dt_s / time_constant_s_);
  WheelArray motors = motor_torque_nm;
  for (int i = 0; i < 4; ++i) {
    double refused_nm = 0.0;
    if (share < 1.0 && motor_torque_nm[i] * omega_radps[i] < 0.0) {
      motors[i] = share * motor_torque_nm[i];
      refused_nm = (1.0 - share) * std::abs(motor_torque_nm[i]);
    }
    friction_torque_nm_[i] += (refused_nm - friction_torque_nm_[i]) * follow;
  }
  return motors;
}

}  // namespace codrive::sim
