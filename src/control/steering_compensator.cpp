#include "control/steering_compensator.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::control {

double compensatedSteering_rad(const SteeringCompensatorParams& params, double delta_target_rad,
                               double ddelta_target_radps, double delta_rad, double ddelta_radps,
                               double delta_max_rad) {
  if (!std::isfinite(delta_target_rad)) return 0.0;
  double command = delta_target_rad;
  if (std::isfinite(delta_rad)) command += params.kp_1 * (delta_target_rad - delta_rad);
  if (std::isfinite(ddelta_target_radps) && std::isfinite(ddelta_radps)) {
    command += params.kd_s * (ddelta_target_radps - ddelta_radps);
  }
  return std::clamp(command, -delta_max_rad, delta_max_rad);
}

}  // namespace codrive::control
