#pragma once
// Steering delay compensation: the steering actuator is given a virtual target ahead of the
// planned angle, delta_act = delta_t + K_P (delta_t - delta) + K_D (ddelta_t - ddelta), with
// delta and ddelta from the steering-shaft sensor, so the compliant, power-limited servo ends up
// where the MPC wants it. Clamped to the steering limit.
#include "control/unset.hpp"

namespace codrive::control {

struct SteeringCompensatorParams {
  double kp_1 = kUnset;                 ///< per rad of position error
  double kd_s = kUnset;                 ///< per rad/s of rate error
};

/// Never returns a non-finite value: non-finite sensor values drop the feedback terms, a
/// non-finite target gives 0.
double compensatedSteering_rad(const SteeringCompensatorParams& params, double delta_target_rad,
                               double ddelta_target_radps, double delta_rad, double ddelta_radps,
                               double delta_max_rad);

}  // namespace codrive::control
