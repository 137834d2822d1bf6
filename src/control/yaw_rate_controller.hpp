#pragma once
// Yaw moment demand from the yaw-rate error: tau_z = K_P (r_target - r). Proportional only, as in
// the paper: the MPC re-plans the yaw rate at 40 Hz, so the fast loop only has to remove the
// model mismatch; an integrator would fight the planner.
#include <cmath>

namespace codrive::control {

struct YawRateControllerParams {
  double kp_nm_per_radps = 2000.0;  ///< yaw moment per rad/s of yaw-rate error
};

inline double yawMomentDemand_nm(const YawRateControllerParams& params, double r_target_radps,
                                 double r_radps) {
  const double moment = params.kp_nm_per_radps * (r_target_radps - r_radps);
  return std::isfinite(moment) ? moment : 0.0;
}

}  // namespace codrive::control
