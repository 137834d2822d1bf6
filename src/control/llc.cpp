#include "control/llc.hpp"

#include <algorithm>
#include <cmath>

#include "control/wheel_torque_limits.hpp"
#include "core/error.hpp"

namespace codrive::control {

namespace {

/// The gains the sub-controllers do not check themselves (unset ones are NaN).
void validateGains(const LlcGains& g) {
  auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!nonNegative(g.yaw.kp_nm_per_radps) || !nonNegative(g.steering.kp_1) || !nonNegative(g.steering.kd_s))
    throw InputError("", 0, "LLC: yaw and steering gains must be finite and >= 0");
  if (g.yaw_schedule.enabled &&
      !(std::isfinite(g.yaw_schedule.reference_delay_s) && g.yaw_schedule.reference_delay_s > 0.0 &&
        std::isfinite(g.yaw_schedule.actuation_delay_s) && g.yaw_schedule.actuation_delay_s > 0.0 &&
        std::isfinite(g.yaw_schedule.full_gain_below_mps) && g.yaw_schedule.full_gain_below_mps > 0.0))
    throw InputError("", 0, "LLC: the yaw gain schedule's delays must be finite and > 0");
  if (g.adaptive_shift && !(std::isfinite(g.estimate_age_reference_s) && g.estimate_age_reference_s >= 0.0))
    throw InputError("", 0, "LLC: the adaptive delay shift's estimate_age_reference_s must be finite and >= 0");
}

}  // namespace

Llc::Llc(const LlcGains& gains, const LlcVehicle& vehicle)
    : gains_(gains),
      vehicle_(vehicle),
      sampler_(gains.sampler),
      acceleration_(gains.acceleration, vehicle),
      loads_(gains.loads, vehicle),
      allocator_(vehicle.geometry(), vehicle.wheel_radius_m),
      steering_lag_(gains.steering_lag) {
  validateGains(gains_);
}

bool Llc::setTrajectory(const TargetTrajectory& trajectory) {
  return sampler_.setTrajectory(trajectory);
}

void Llc::reset() {
  sampler_.clear();
  acceleration_.reset();
  loads_.reset();
  steering_lag_.reset();
  clock_.reset();
  diagnostics_ = LlcDiagnostics{};
}

ActuatorCommand Llc::step(double t_s, const VehicleState& est) {
  const double dt = clock_.tick(t_s);
  const double vx = finiteOr(est.vx_mps, 0.0);
  const double r = finiteOr(est.r_radps, 0.0);

  LlcDiagnostics& d = diagnostics_;
  d.t_s = t_s;
  steering_lag_.observe(est.t_s, est.delta_rad);
  d.delay_shift_s = gains_.sampler.delay_shift_s;
  if (gains_.adaptive_shift) {
    const double age_s = std::isfinite(t_s - est.t_s) ? std::clamp(t_s - est.t_s, 0.0, 0.2) : 0.0;
    d.delay_shift_s = std::max(0.0, d.delay_shift_s + steering_lag_.lag_s() - gains_.steering_lag.configured_s +
                                        age_s - gains_.estimate_age_reference_s);
  }
  d.targets = sampler_.sample(t_s, vx, d.delay_shift_s);
  d.fallback = d.targets.fallback;
  d.normal_load_n = loads_.update(vx, est.ax_mps2, est.ay_mps2, dt);
  d.torque_limit_nm = wheelTorqueLimits_nm(vehicle_, est.omega_radps);
  const TorqueBox box = torqueBox(d.torque_limit_nm);

  YawRateControllerParams yaw = gains_.yaw;
  yaw.kp_nm_per_radps = scheduledYawGain_nm_per_radps(gains_.yaw, gains_.yaw_schedule, t_s - est.t_s, vx);
  d.yaw_moment_demand_nm = yawMomentDemand_nm(yaw, d.targets.r_radps, r);
  const AccelerationControllerOutput acc = acceleration_.step(
      d.targets.ax_mps2, est.ax_mps2, vx, dt, -box.total_nm, box.total_nm);
  d.total_torque_demand_nm = acc.total_torque_nm;
  d.feedforward_nm = acc.feedforward_nm;
  d.feedback_nm = acc.feedback_nm;
  d.integral_nm = acc.integral_nm;
  d.total_saturated = acc.saturated;

  // The front forces act along the measured wheel heading.
  const double delta_measured = finiteOr(est.delta_rad, d.targets.delta_rad);
  const TorqueAllocation split =
      allocator_.allocate(d.total_torque_demand_nm, d.yaw_moment_demand_nm, d.normal_load_n,
                          delta_measured, box.lower_nm, d.torque_limit_nm);
  d.total_torque_nm = split.total_nm;
  d.yaw_moment_nm = split.yaw_moment_nm;
  d.wheel_limited = split.limited;
  d.wheel_at_limit = split.at_limit;

  ActuatorCommand command;
  command.torque_nm = split.torque_nm;
  command.steering_rad = compensatedSteering_rad(gains_.steering, d.targets.delta_rad,
                                                 d.targets.ddelta_radps, est.delta_rad,
                                                 est.ddelta_radps, vehicle_.delta_max_rad);
  command.brake_pressure_pa = 0.0;  // regenerative braking only, as in the paper's runs
  d.steering_command_rad = command.steering_rad;
  steering_lag_.recordCommand(t_s, command.steering_rad);
  d.steering_saturated = std::abs(command.steering_rad) >= vehicle_.delta_max_rad;
  return command;
}

}  // namespace codrive::control
