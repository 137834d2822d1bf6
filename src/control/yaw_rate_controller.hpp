#pragma once
// Yaw moment demand from the yaw-rate error: tau_z = K_P (r_target - r). Proportional only, as in
// the paper: the MPC re-plans the yaw rate at 40 Hz, so the fast loop only has to remove the
// model mismatch; an integrator would fight the planner.
#include <algorithm>
#include <cmath>

#include "control/unset.hpp"

namespace codrive::control {

struct YawRateControllerParams {
  double kp_nm_per_radps = kUnset;      ///< yaw moment per rad/s of yaw-rate error
};

/// The yaw loop is an integrator (I_z r' = tau_z) behind a delay tau: sensor latency, torque bus
/// and the motors' response. Its crossover is K_P / I_z and its phase margin pi/2 - K_P tau / I_z,
/// so a gain tuned at one loop delay keeps its margin at another when K_P tau stays constant.
/// The sensor latency is measured on every tick (the estimate's age: its time stamp against the
/// controller's clock); the actuation part is configured. The gain never rises above the tuned
/// one (a fresher estimate does not make the car's own yaw damping any weaker).
/// With speed: the tyres' own yaw and side-slip damping falls as 1 / v_x, so at high speed the
/// yaw mode the loop closes around is lightly damped and a car lighter in yaw than its model
/// (a smaller I_z) limit-cycles at the full gain. Above a speed the gain falls as 1 / v_x.
struct YawGainSchedule {
  bool enabled = false;
  double reference_delay_s = kUnset;    ///< the loop delay kp_nm_per_radps was tuned for
  double actuation_delay_s = kUnset;    ///< the part the estimate's age does not show
  double full_gain_below_mps = kUnset;  ///< above this speed the gain falls as 1 / v_x
};

/// K_P for an estimate latency_s old at speed vx_mps (non-finite or negative ages count as zero).
inline double scheduledYawGain_nm_per_radps(const YawRateControllerParams& params, const YawGainSchedule& schedule,
                                            double latency_s, double vx_mps) {
  if (!schedule.enabled) return params.kp_nm_per_radps;
  const double age_s = std::isfinite(latency_s) ? std::clamp(latency_s, 0.0, 1.0) : 0.0;
  const double delay_ratio = schedule.reference_delay_s / (schedule.actuation_delay_s + age_s);
  const double speed_ratio =
      std::isfinite(vx_mps) && vx_mps > schedule.full_gain_below_mps ? schedule.full_gain_below_mps / vx_mps : 1.0;
  return params.kp_nm_per_radps * std::min(1.0, delay_ratio) * speed_ratio;
}

inline double yawMomentDemand_nm(const YawRateControllerParams& params, double r_target_radps,
                                 double r_radps) {
  const double moment = params.kp_nm_per_radps * (r_target_radps - r_radps);
  return std::isfinite(moment) ? moment : 0.0;
}

}  // namespace codrive::control
