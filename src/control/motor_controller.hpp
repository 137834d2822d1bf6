#pragma once
// Drive motor controller with traction control, one instance for the four wheel-hub motors,
// run at 1 kHz. It tracks the LLC's wheel torque requests and keeps every wheel inside a
// slip-ratio band expressed as a wheel-speed band (EV traction control): while the wheel speed
// is inside the band the request passes through (clamped to the torque limit); when a wheel
// spins up above the band a PI controller on the wheel-speed excess cuts the drive torque, when
// it locks below the band it cuts the braking torque. The band is
//   omega R in [v + slip_min * max(|v|, v_min), v + slip_max * max(|v|, v_min)],
// so it stays well defined at standstill (v_min floor), and the integral action settles a
// spinning wheel on the band edge, i.e. at the configured slip ratio.
#include "core/signals.hpp"
#include "control/unset.hpp"

namespace codrive::control {

struct MotorControllerParams {
  bool traction_control = true;         ///< the file's motor.traction_control
  double slip_ratio_max_1 = kUnset;     ///< upper slip bound, near the tyre's force peak
  double slip_ratio_min_1 = kUnset;     ///< lower slip bound (braking)
  double slip_speed_min_mps = kUnset;   ///< floor of the slip-ratio denominator (standstill)
  double kp_nm_per_mps = kUnset;        ///< torque cut per m/s of wheel-speed excess
  double ki_nm_per_m = kUnset;          ///< integral gain, N m per (m/s * s)
  double torque_max_nm = kUnset;        ///< per-wheel motor torque limit (drive and regen)
  double wheel_radius_m = kUnset;       ///< dynamic tyre radius
};

/// Throws InputError when a parameter is non-finite or outside its meaning
/// (slip_min < 0 < slip_max, positive floor, gains >= 0, positive limit and radius).
void validateMotorControllerParams(const MotorControllerParams& params);

/// What the traction control did in the last step (for logging).
struct MotorControllerStatus {
  WheelArray slip_ratio_1{};          ///< (omega R - v) / max(|v|, v_min)
  WheelArray torque_cut_nm{};         ///< request minus output (0 when passed through)
  std::array<bool, 4> spin_limited{}; ///< drive torque cut because the wheel spins up
  std::array<bool, 4> lock_limited{}; ///< braking torque cut because the wheel locks
  std::array<bool, 4> invalid_input{};///< non-finite input on that wheel: torque 0
};

class MotorController {
 public:
  explicit MotorController(const MotorControllerParams& params);

  /// One control step. torque_request_nm: LLC wheel torques; omega_radps: measured wheel spin;
  /// wheel_ground_speed_mps: wheel-centre speed along the wheel heading (wheelGroundSpeeds());
  /// dt_s: time since the last step (a non-positive or non-finite dt freezes the integrators).
  /// Allocation-free, never throws; a wheel with non-finite input gets zero torque.
  WheelArray step(const WheelArray& torque_request_nm, const WheelArray& omega_radps,
                  const WheelArray& wheel_ground_speed_mps, double dt_s);

  /// Forget the integrator states.
  void reset();

  const MotorControllerParams& params() const { return params_; }
  const MotorControllerStatus& status() const { return status_; }

 private:
  MotorControllerParams params_;
  WheelArray spin_integral_nm_{};  ///< accumulated drive-torque cut, >= 0
  WheelArray lock_integral_nm_{};  ///< accumulated braking-torque cut, >= 0
  MotorControllerStatus status_;
};

}  // namespace codrive::control
