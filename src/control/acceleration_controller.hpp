#pragma once
// Total wheel torque demand for a longitudinal-acceleration target:
//   tau_total = PID(a_x_target - a_x) + R (m_eq a_x_target + F_drag(v) + F_roll(v)),
// where m_eq is the mass including the drive train (chassis + 4 I_w / R^2) and the last two
// terms are the resistances at the current speed, so the feed-forward alone already delivers the
// target on a car that matches the nominal data; the PID only removes the mismatch.
// Anti-windup: conditional integration (the integrator freezes while the output is saturated
// in the direction the error pushes) plus a clamp of the integral term to the output range.
#include "control/llc_vehicle.hpp"
#include "control/unset.hpp"

namespace codrive::control {

struct AccelerationControllerParams {
  double kp_nm_per_mps2 = kUnset;       ///< total torque per m/s^2 of acceleration error
  double ki_nm_per_mps = kUnset;        ///< per m/s of integrated error
  double kd_nms_per_mps2 = kUnset;      ///< per m/s^3 of error rate
  double d_filter_time_s = kUnset;      ///< first-order filter on the derivative (IMU noise)
  double roll_speed_band_mps = kUnset;  ///< rolling resistance fades in over this speed (standstill)
};

struct AccelerationControllerOutput {
  double total_torque_nm = 0.0;    ///< clamped to the given range
  double feedforward_nm = 0.0;
  double feedback_nm = 0.0;        ///< P + I + D
  double integral_nm = 0.0;        ///< the I term
  bool saturated = false;               ///< the unclamped demand was outside the range
};

class AccelerationController {
 public:
  AccelerationController(const AccelerationControllerParams& params, const LlcVehicle& vehicle);

  /// Feed-forward torque (sum over the wheels) for a target acceleration at speed vx.
  double feedforward_nm(double ax_target_mps2, double vx_mps) const;

  /// One step. dt_s <= 0 (first tick) skips integration and differentiation.
  /// [torque_min_nm, torque_max_nm]: what the four wheels can deliver together.
  AccelerationControllerOutput step(double ax_target_mps2, double ax_mps2, double vx_mps,
                                    double dt_s, double torque_min_nm, double torque_max_nm);
  void reset();

 private:
  AccelerationControllerParams params_;
  LlcVehicle vehicle_;
  double integral_nm_ = 0.0;
  double filtered_derivative_mps3_ = 0.0;
  double previous_error_mps2_ = 0.0;
  bool has_previous_ = false;
};

}  // namespace codrive::control
