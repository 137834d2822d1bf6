#pragma once
// Four wheel-hub motors and the hydraulic brakes.
// Motors: torque limit, constant-power field weakening above the base speed T_max = P_max / w,
// a fade to zero at the maximum wheel speed, a shared battery power limit on drive power, a
// first-order torque response; braking (negative) torque is regenerative and fades out at low
// wheel speed, so the motors never drive the car backwards.
// Regeneration is limited by the accumulator's charge power; the friction brakes take the rest
// of the motors' braking torque (sim/car/brake_blend.hpp).
// Brakes: the blend's torque per wheel plus, only when hydraulic_brakes, the pressure request
// with a first-order build-up -> torque magnitude per wheel by the front/rear bias; the wheel
// integrator applies it against the rotation.
#include "core/signals.hpp"
#include "sim/car/brake_blend.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::sim {

class Powertrain {
 public:
  explicit Powertrain(const PowertrainParams& motors, const BrakeParams& brakes);

  void reset();
  /// Advances the motor torques and the brake pressure by dt_s for the given wheel speeds.
  void step(const ActuatorCommand& cmd, const WheelArray& omega_radps, double dt_s);

  const WheelArray& motorTorque_nm() const { return motor_torque_nm_; }   ///< applied, signed
  const WheelArray& brakeTorque_nm() const { return brake_torque_nm_; }   ///< magnitude, >= 0
  /// The part of brakeTorque_nm() the blend asked for (beyond the charge limit).
  const WheelArray& blendTorque_nm() const { return blend_.frictionTorque_nm(); }
  double brakePressure_pa() const { return brake_pressure_pa_; }

  /// Torque limit of one motor at wheel speed omega (field weakening, speed fade).
  double torqueLimit_nm(double omega_radps) const;
  /// Request clamped to the motor limit, with the regenerative fade at low speed.
  double limitTorque_nm(double request_nm, double omega_radps) const;

 private:
  PowertrainParams motors_;
  BrakeParams brakes_;
  BrakeBlend blend_;
  WheelArray lagged_torque_nm_{};  ///< state of the first-order torque response
  WheelArray motor_torque_nm_{};
  WheelArray brake_torque_nm_{};
  double brake_pressure_pa_ = 0.0;
};

}  // namespace codrive::sim
