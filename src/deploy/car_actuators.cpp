#include "deploy/car_actuators.hpp"

#include <algorithm>

namespace codrive::deploy {
namespace {

constexpr double kSpeedGain_1ps = 2.0;  // the car's own speed control: 0.5 s to close a speed error

}  // namespace

CarActuators::CarActuators(const sim::CarParams& car, double timeout_s, Links links)
    : mass_kg_(car.chassis.mass_kg),
      wheel_radius_m_(car.wheels.radius_m),
      torque_max_nm_(car.powertrain.motor_torque_max_nm),
      timeout_s_(timeout_s),
      links_(links) {}

WheelArray CarActuators::wheelTorques(const sim::ActuatorsMessage& m, double vx_mps) const {
  switch (m.profile) {
    case sim::ActuatorProfile::kWheelTorques:
      return m.wheel_torque_nm;
    case sim::ActuatorProfile::kAxleTorques: {
      const double front = 0.5 * m.axle_torque_nm[0], rear = 0.5 * m.axle_torque_nm[1];
      return {front, front, rear, rear};
    }
    case sim::ActuatorProfile::kAckermann: {
      const double force_n = mass_kg_ * (m.acceleration_mps2 + kSpeedGain_1ps * (m.speed_mps - vx_mps));
      const double per_wheel = std::clamp(0.25 * force_n * wheel_radius_m_, -torque_max_nm_, torque_max_nm_);
      return {per_wheel, per_wheel, per_wheel, per_wheel};
    }
  }
  return {};
}

void CarActuators::step(double t_s) {
  const sim::ActuatorsMessage* m = links_.actuators.receive(t_s);
  if (m && links_.actuators.deliveredCount() != seen_) {
    seen_ = links_.actuators.deliveredCount();
    last_new_s_ = t_s;
  }
  if (!failsafe_ && m && t_s - last_new_s_ > timeout_s_) {
    failsafe_ = true;
    failsafe_since_s_ = t_s;
  }
  sim::TorqueMessage out{t_s, {}};
  if (failsafe_) {
    out.torque_nm.fill(-torque_max_nm_);
  } else if (m) {
    // the speed the wheels show (their mean times the radius), not the body's true speed
    const VehicleState* sensed = links_.sensors.receive(t_s);
    double wheel_speed_mps = 0.0;
    if (sensed)
      for (double omega : sensed->omega_radps) wheel_speed_mps += 0.25 * omega * wheel_radius_m_;
    out.torque_nm = wheelTorques(*m, wheel_speed_mps);
  }
  links_.torque.send(t_s, out);
}

}  // namespace codrive::deploy
