#include "sim/car/powertrain.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {

Powertrain::Powertrain(const PowertrainParams& motors, const BrakeParams& brakes)
    : motors_(motors), brakes_(brakes), blend_(motors.charge_power_max_w, brakes.time_constant_s) {}

void Powertrain::reset() {
  blend_.reset();
  lagged_torque_nm_.fill(0.0);
  motor_torque_nm_.fill(0.0);
  brake_torque_nm_.fill(0.0);
  brake_pressure_pa_ = 0.0;
}

double Powertrain::torqueLimit_nm(double omega_radps) const {
  const double w = std::abs(omega_radps);
  double limit = motors_.motor_torque_max_nm;
  if (w * limit > motors_.motor_power_max_w) limit = motors_.motor_power_max_w / w;
  // Fade over the last 5 % below the maximum speed instead of a hard cut.
  const double w_max = motors_.wheel_speed_max_radps;
  const double fade = std::clamp((w_max - w) / (0.05 * w_max), 0.0, 1.0);
  return limit * fade;
}

double Powertrain::limitTorque_nm(double request_nm, double omega_radps) const {
  const double limit = torqueLimit_nm(omega_radps);
  double torque = std::clamp(request_nm, -limit, limit);
  if (torque < 0.0) torque *= std::clamp(omega_radps / motors_.regen_fade_speed_radps, 0.0, 1.0);
  return torque;
}

void Powertrain::step(const ActuatorCommand& cmd, const WheelArray& omega_radps, double dt_s) {
  WheelArray target{};
  double drive_power_w = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double request = std::isfinite(cmd.torque_nm[i]) ? cmd.torque_nm[i] : 0.0;
    target[i] = limitTorque_nm(request, omega_radps[i]);
    drive_power_w += std::max(target[i] * omega_radps[i], 0.0);
  }
  if (drive_power_w > motors_.battery_power_max_w) {
    const double scale = motors_.battery_power_max_w / drive_power_w;
    for (int i = 0; i < 4; ++i)
      if (target[i] * omega_radps[i] > 0.0) target[i] *= scale;
  }
  const double blend = 1.0 - std::exp(-dt_s / motors_.torque_time_constant_s);
  for (int i = 0; i < 4; ++i) {
    lagged_torque_nm_[i] += (target[i] - lagged_torque_nm_[i]) * blend;
    // The limits hold for the response too (the wheel speed moved while the torque lagged).
    motor_torque_nm_[i] = limitTorque_nm(lagged_torque_nm_[i], omega_radps[i]);
  }
  // what the accumulator cannot take goes to the friction brakes
  motor_torque_nm_ = blend_.step(motor_torque_nm_, omega_radps, dt_s);

  double pressure_request = 0.0;
  if (motors_.hydraulic_brakes && std::isfinite(cmd.brake_pressure_pa))
    pressure_request = std::clamp(cmd.brake_pressure_pa, 0.0, brakes_.pressure_max_pa);
  brake_pressure_pa_ += (pressure_request - brake_pressure_pa_) *
                        (1.0 - std::exp(-dt_s / brakes_.time_constant_s));
  const double total_nm = brake_pressure_pa_ * brakes_.torque_per_pressure_nm_per_pa;
  const double front_nm = 0.5 * brakes_.bias_front_1 * total_nm;
  const double rear_nm = 0.5 * (1.0 - brakes_.bias_front_1) * total_nm;
  const WheelArray& blend_nm = blend_.frictionTorque_nm();
  brake_torque_nm_ = {front_nm + blend_nm[0], front_nm + blend_nm[1], rear_nm + blend_nm[2], rear_nm + blend_nm[3]};
}

}  // namespace codrive::sim
