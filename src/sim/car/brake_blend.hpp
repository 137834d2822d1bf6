#pragma once
// Brake blending of the car's brake-by-wire: the accumulator accepts at most a net charge power
// (regeneration less what the other motors draw at the same time, as on the DC bus), so the
// motors' braking torques are scaled down to it, and each wheel's friction brake takes the part
// of its motor's braking torque that was refused, with the hydraulic lag. The braking torque a
// wheel realises is thus the motor's, the refused part delayed by the hydraulics; per wheel, so
// a yaw moment by braking keeps its size too. A charge limit above every braking power leaves
// the motors as they were and the friction brakes at zero.
#include "core/signals.hpp"

namespace codrive::sim {

/// The share (0..1) of the braking motors' torque the accumulator accepts: 1 while the net
/// charge power sum(max(-T w, 0)) - sum(max(T w, 0)) stays within charge_power_max_w.
double regenShare(const WheelArray& torque_nm, const WheelArray& omega_radps, double charge_power_max_w);

/// The torque each wheel gets: its motor's (signed) less its friction brake's magnitude against
/// the rotation (none at standstill).
WheelArray wheelTorque_nm(const WheelArray& motor_torque_nm, const WheelArray& brake_torque_nm,
                          const WheelArray& omega_radps);

class BrakeBlend {
 public:
  BrakeBlend(double charge_power_max_w, double hydraulic_time_constant_s);

  void reset();
  /// The motors' torques as they would act (signed) at the wheel speeds -> the motors' torques
  /// within the charge limit; the friction brakes move toward the refused part over dt_s.
  WheelArray step(const WheelArray& motor_torque_nm, const WheelArray& omega_radps, double dt_s);
  /// The friction brakes' torque magnitudes (>= 0), acting against each wheel's rotation.
  const WheelArray& frictionTorque_nm() const { return friction_torque_nm_; }

 private:
  double charge_power_max_w_;
  double time_constant_s_;
  WheelArray friction_torque_nm_{};
};

}  // namespace codrive::sim
