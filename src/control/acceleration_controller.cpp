#include "control/acceleration_controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace codrive::control {

AccelerationController::AccelerationController(const AccelerationControllerParams& params,
                                               const LlcVehicle& vehicle)
    : params_(params), vehicle_(vehicle) {
  validateLlcVehicle(vehicle_);
  auto ok = [](double v) { return std::isfinite(v) && v >= 0.0 && v < 1e6; };
  if (!ok(params.kp_nm_per_mps2) || !ok(params.ki_nm_per_mps) || !ok(params.kd_nms_per_mps2) ||
      !ok(params.d_filter_time_s) || !ok(params.roll_speed_band_mps)) {
    throw InputError("", 0, "acceleration controller: gains must be finite and >= 0");
  }
}

void AccelerationController::reset() {
  integral_nm_ = 0.0;
  filtered_derivative_mps3_ = 0.0;
  previous_error_mps2_ = 0.0;
  has_previous_ = false;
}

double AccelerationController::feedforward_nm(double ax_target_mps2, double vx_mps) const {
  const double drag_n = vehicle_.drag_coeff_ns2pm2 * vx_mps * std::abs(vx_mps);
  // Rolling resistance opposes motion; at standstill it is static friction and needs no torque.
  const double roll_fraction =
      params_.roll_speed_band_mps > 0.0
          ? std::clamp(vx_mps / params_.roll_speed_band_mps, -1.0, 1.0)
          : (vx_mps > 0.0 ? 1.0 : (vx_mps < 0.0 ? -1.0 : 0.0));
  const double roll_n = vehicle_.rolling_resistance_n * roll_fraction;
  return vehicle_.wheel_radius_m *
         (vehicle_.equivalentMass_kg() * ax_target_mps2 + drag_n + roll_n);
}

AccelerationControllerOutput AccelerationController::step(double ax_target_mps2, double ax_mps2,
                                                          double vx_mps, double dt_s,
                                                          double torque_min_nm,
                                                          double torque_max_nm) {
  AccelerationControllerOutput out;
  if (!std::isfinite(ax_target_mps2)) ax_target_mps2 = 0.0;
  if (!std::isfinite(vx_mps)) vx_mps = 0.0;
  // A broken IMU value drops the feedback for this tick rather than poisoning the integrator.
  const bool measured = std::isfinite(ax_mps2);
  const double error = measured ? ax_target_mps2 - ax_mps2 : 0.0;
  const double dt = (std::isfinite(dt_s) && dt_s > 0.0) ? dt_s : 0.0;

  if (measured && dt > 0.0 && has_previous_) {
    const double raw_derivative = (error - previous_error_mps2_) / dt;
    const double alpha = dt / (params_.d_filter_time_s + dt);
    filtered_derivative_mps3_ += alpha * (raw_derivative - filtered_derivative_mps3_);
  }
  if (measured) {
    previous_error_mps2_ = error;
    has_previous_ = true;
  }

  out.feedforward_nm = feedforward_nm(ax_target_mps2, vx_mps);
  const double proportional = params_.kp_nm_per_mps2 * error;
  const double derivative = params_.kd_nms_per_mps2 * filtered_derivative_mps3_;
  const double unclamped_now =
      out.feedforward_nm + proportional + integral_nm_ + derivative;

  // Conditional integration: integrate unless the output is already beyond a limit and the
  // error would push it further.
  const bool pushes_up = error > 0.0;
  const bool blocked = (unclamped_now >= torque_max_nm && pushes_up) ||
                       (unclamped_now <= torque_min_nm && !pushes_up && error < 0.0);
  if (!blocked && dt > 0.0) integral_nm_ += params_.ki_nm_per_mps * error * dt;
  // The integral alone never needs more than the whole output range.
  const double range_nm = std::max(torque_max_nm - torque_min_nm, 0.0);
  integral_nm_ = std::clamp(integral_nm_, -range_nm, range_nm);

  out.integral_nm = integral_nm_;
  out.feedback_nm = proportional + integral_nm_ + derivative;
  const double unclamped = out.feedforward_nm + out.feedback_nm;
  out.saturated = unclamped > torque_max_nm || unclamped < torque_min_nm;
  out.total_torque_nm = std::clamp(unclamped, torque_min_nm, torque_max_nm);
  return out;
}

}  // namespace codrive::control
