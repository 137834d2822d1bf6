#include "control/motor_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "control/wheel_geometry.hpp"
#include "core/error.hpp"

namespace codrive::control {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("", 0, "motor controller: " + what);
}

}  // namespace

void validateMotorControllerParams(const MotorControllerParams& p) {
  auto finite = [](double v) { return std::isfinite(v); };
  require(finite(p.slip_ratio_max_1) && p.slip_ratio_max_1 > 0.0 && p.slip_ratio_max_1 <= 1.0,
          "slip_ratio_max_1 must be in (0, 1]");
  require(finite(p.slip_ratio_min_1) && p.slip_ratio_min_1 < 0.0 && p.slip_ratio_min_1 >= -1.0,
          "slip_ratio_min_1 must be in [-1, 0)");
  require(finite(p.slip_speed_min_mps) && p.slip_speed_min_mps > 0.0 &&
              p.slip_speed_min_mps <= 20.0,
          "slip_speed_min_mps must be in (0, 20]");
  require(finite(p.kp_nm_per_mps) && p.kp_nm_per_mps >= 0.0 && p.kp_nm_per_mps <= 1e5,
          "kp_nm_per_mps must be in [0, 1e5]");
  require(finite(p.ki_nm_per_m) && p.ki_nm_per_m >= 0.0 && p.ki_nm_per_m <= 1e7,
          "ki_nm_per_m must be in [0, 1e7]");
  require(finite(p.torque_max_nm) && p.torque_max_nm > 0.0 && p.torque_max_nm <= 1e5,
          "torque_max_nm must be in (0, 1e5]");
  require(finite(p.wheel_radius_m) && p.wheel_radius_m > 0.0 && p.wheel_radius_m <= 5.0,
          "wheel_radius_m must be in (0, 5]");
}

MotorController::MotorController(const MotorControllerParams& params) : params_(params) {
  validateMotorControllerParams(params_);
}

void MotorController::reset() {
  spin_integral_nm_.fill(0.0);
  lock_integral_nm_.fill(0.0);
  status_ = MotorControllerStatus{};
}

WheelArray MotorController::step(const WheelArray& torque_request_nm,
                                 const WheelArray& omega_radps,
                                 const WheelArray& wheel_ground_speed_mps, double dt_s) {
  const MotorControllerParams& p = params_;
  const double dt = (std::isfinite(dt_s) && dt_s > 0.0) ? dt_s : 0.0;
  WheelArray torque_nm{};
  for (int i = 0; i < 4; ++i) {
    const double request = torque_request_nm[i];
    const double omega = omega_radps[i];
    const double v = wheel_ground_speed_mps[i];
    status_.spin_limited[i] = false;
    status_.lock_limited[i] = false;
    if (!std::isfinite(request) || !std::isfinite(omega) || !std::isfinite(v)) {
      // A torque derived from garbage is worse than none; the integrators keep their state.
      status_.invalid_input[i] = true;
      status_.slip_ratio_1[i] = 0.0;
      status_.torque_cut_nm[i] = std::isfinite(request) ? request : 0.0;
      torque_nm[i] = 0.0;
      continue;
    }
    status_.invalid_input[i] = false;

    const double demand = std::clamp(request, -p.torque_max_nm, p.torque_max_nm);
    const double slip_scale_mps = std::max(std::abs(v), p.slip_speed_min_mps);
    const double wheel_speed_mps = omega * p.wheel_radius_m;
    status_.slip_ratio_1[i] = wheelSlipRatio_1(omega, v, p.wheel_radius_m, p.slip_speed_min_mps);

    if (!p.traction_control) {
      torque_nm[i] = demand;
      status_.torque_cut_nm[i] = request - demand;
      continue;
    }

    // Signed distances beyond the band edges in wheel-surface speed: positive = outside.
    const double spin_excess_mps = wheel_speed_mps - (v + p.slip_ratio_max_1 * slip_scale_mps);
    const double lock_excess_mps = (v + p.slip_ratio_min_1 * slip_scale_mps) - wheel_speed_mps;

    // Integrators grow while outside the band and unwind inside it (negative excess); each is
    // clamped between zero and the torque it can cut (anti-windup), so a wheel that is back in
    // the band returns smoothly to the plain request.
    const double drive_demand = std::max(demand, 0.0);
    const double brake_demand = std::max(-demand, 0.0);
    spin_integral_nm_[i] =
        std::clamp(spin_integral_nm_[i] + p.ki_nm_per_m * spin_excess_mps * dt, 0.0, drive_demand);
    lock_integral_nm_[i] =
        std::clamp(lock_integral_nm_[i] + p.ki_nm_per_m * lock_excess_mps * dt, 0.0, brake_demand);

    double out = demand;
    if (demand > 0.0) {
      const double cut = p.kp_nm_per_mps * std::max(spin_excess_mps, 0.0) + spin_integral_nm_[i];
      out = std::max(demand - cut, 0.0);  // never turns a drive request into braking
      status_.spin_limited[i] = cut > 0.0;
    } else if (demand < 0.0) {
      const double cut = p.kp_nm_per_mps * std::max(lock_excess_mps, 0.0) + lock_integral_nm_[i];
      out = std::min(demand + cut, 0.0);  // never turns a braking request into drive
      status_.lock_limited[i] = cut > 0.0;
    }
    torque_nm[i] = out;
    status_.torque_cut_nm[i] = request - out;
  }
  return torque_nm;
}

}  // namespace codrive::control
