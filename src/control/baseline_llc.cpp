#include "control/baseline_llc.hpp"

#include <algorithm>
#include <cmath>

#include "control/llc.hpp"
#include "control/wheel_torque_limits.hpp"
#include "core/error.hpp"

namespace codrive::control {

double steadyStateYawRate_radps(double vx_mps, double delta_rad, double wheelbase_m,
                                double understeer_gradient_rads2pm) {
  return vx_mps * delta_rad / (wheelbase_m + understeer_gradient_rads2pm * vx_mps * vx_mps);
}

BaselineLlc::BaselineLlc(const BaselineLlcGains& gains, const LlcVehicle& vehicle, double hold_s)
    : gains_(gains),
      vehicle_(vehicle),
      hold_s_(hold_s),
      sampler_(gains.sampler),
      loads_(gains.loads, vehicle),
      allocator_(vehicle.geometry(), vehicle.wheel_radius_m) {
  validateLlcVehicle(vehicle_);
  if (!std::isfinite(gains.understeer_gradient_rads2pm) || gains.understeer_gradient_rads2pm < 0.0 ||
      !std::isfinite(gains.yaw.kp_nm_per_radps) || gains.yaw.kp_nm_per_radps < 0.0) {
    throw InputError("", 0, "baseline LLC: gains must be finite and >= 0");
  }
  if (!std::isfinite(hold_s) || hold_s < 0.0) throw InputError("", 0, "baseline LLC: hold time must be >= 0");
  if (gains.sampler.delay_shift_s != 0.0) throw InputError("", 0, "baseline LLC: no delay shift");
}

bool BaselineLlc::setTrajectory(const TargetTrajectory& trajectory) {
  if (!sampler_.setTrajectory(trajectory)) return false;
  // the first input, as it stands when the next solve replaces it (lifted states are linear in
  // a stage, so this is x_0 + u_0 T_mpc); read once, then held
  const double t0 = trajectory.t_s.front();
  held_ = sampler_.sample(t0 + std::min(hold_s_, trajectory.t_s.back() - t0), trajectory.vx_mps.front());
  trajectory_end_s_ = trajectory.t_s.back();
  return true;
}

void BaselineLlc::reset() {
  sampler_.clear();
  held_ = LlcTargets{};
  trajectory_end_s_ = -1e300;
  loads_.reset();
  clock_.reset();
  diagnostics_ = LlcDiagnostics{};
}

ActuatorCommand BaselineLlc::step(double t_s, const VehicleState& est) {
  const double dt = clock_.tick(t_s);
  const double vx = finiteOr(est.vx_mps, 0.0);
  const double r = finiteOr(est.r_radps, 0.0);

  LlcDiagnostics& d = diagnostics_;
  d.t_s = t_s;
  // the held command while its trajectory lasts; past its end (or before any) the slow-down
  const LlcTargets planned = t_s <= trajectory_end_s_ ? held_ : sampler_.sample(t_s, vx);
  d.targets = planned;
  d.fallback = planned.fallback;
  const double delta_target =
      std::clamp(planned.delta_rad, -vehicle_.delta_max_rad, vehicle_.delta_max_rad);
  // The yaw-rate target comes from the steering, not from the planner's yaw rate.
  d.targets.r_radps = steadyStateYawRate_radps(vx, delta_target, vehicle_.wheelbase_m(),
                                               gains_.understeer_gradient_rads2pm);
  d.normal_load_n = loads_.update(vx, est.ax_mps2, est.ay_mps2, dt);
  d.torque_limit_nm = wheelTorqueLimits_nm(vehicle_, est.omega_radps);
  const TorqueBox box = torqueBox(d.torque_limit_nm);

  d.yaw_moment_demand_nm = yawMomentDemand_nm(gains_.yaw, d.targets.r_radps, r);
  // The planner's force per axle drives both axles: 2 F_M at radius R. In the slow-down there
  // is no planned force, so the deceleration target is turned into one.
  const double fm_n = planned.fallback ? 0.5 * vehicle_.equivalentMass_kg() * planned.ax_mps2
                                       : planned.fm_n;
  const double demand_nm = 2.0 * fm_n * vehicle_.wheel_radius_m;
  d.total_torque_demand_nm = std::clamp(demand_nm, -box.total_nm, box.total_nm);
  d.total_saturated = std::abs(demand_nm) > box.total_nm;
  d.feedforward_nm = 0.0;
  d.feedback_nm = 0.0;
  d.integral_nm = 0.0;

  const double delta_measured = finiteOr(est.delta_rad, delta_target);
  const TorqueAllocation split =
      allocator_.allocate(d.total_torque_demand_nm, d.yaw_moment_demand_nm, d.normal_load_n,
                          delta_measured, box.lower_nm, d.torque_limit_nm);
  d.total_torque_nm = split.total_nm;
  d.yaw_moment_nm = split.yaw_moment_nm;
  d.wheel_limited = split.limited;
  d.wheel_at_limit = split.at_limit;

  ActuatorCommand command;
  command.torque_nm = split.torque_nm;
  command.steering_rad = delta_target;
  command.brake_pressure_pa = 0.0;
  d.steering_command_rad = delta_target;
  d.steering_saturated = std::abs(delta_target) >= vehicle_.delta_max_rad;
  return command;
}

}  // namespace codrive::control
