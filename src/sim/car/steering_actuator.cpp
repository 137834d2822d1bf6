#include "sim/car/steering_actuator.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {

SteeringActuator::SteeringActuator(const SteeringParams& params)
    : params_(params) {}

void SteeringActuator::reset(double angle_rad) {
  angle_rad_ = std::clamp(angle_rad, -params_.angle_max_rad, params_.angle_max_rad);
  reference_rad_ = angle_rad_;
  rate_radps_ = 0.0;
}

void SteeringActuator::step(double request_rad, double dt_s) {
  const double limit = params_.angle_max_rad;
  const double max_change = params_.rate_max_radps * dt_s;
  reference_rad_ += std::clamp(std::clamp(request_rad, -limit, limit) - reference_rad_, -max_change, max_change);

  // Second-order follower, semi-implicit Euler (stable for omega_n dt well below 1).
  const double wn = params_.natural_frequency_radps;
  const double accel = wn * wn * (reference_rad_ - angle_rad_) -
                       2.0 * params_.damping_ratio_1 * wn * rate_radps_;
  rate_radps_ += accel * dt_s;
  angle_rad_ += rate_radps_ * dt_s;
  if (std::abs(angle_rad_) > limit) {  // end stop
    angle_rad_ = std::copysign(limit, angle_rad_);
    rate_radps_ = 0.0;
  }
}

}  // namespace codrive::sim
