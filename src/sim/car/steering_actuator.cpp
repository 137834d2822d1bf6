#include "sim/car/steering_actuator.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {

SteeringActuator::SteeringActuator(const SteeringParams& params)
    : params_(params), delayed_request_(params.delay_s, 1e-4, 0.0) {}

void SteeringActuator::reset(double angle_rad) {
  angle_rad_ = std::clamp(angle_rad, -params_.angle_max_rad, params_.angle_max_rad);
  reference_rad_ = angle_rad_;
  rate_radps_ = 0.0;
  delayed_request_.reset(angle_rad_);
}

void SteeringActuator::step(double request_rad, double t_s, double dt_s) {
  const double limit = params_.angle_max_rad;
  delayed_request_.push(t_s, std::clamp(request_rad, -limit, limit));
  const double max_change = params_.rate_max_radps * dt_s;
  reference_rad_ += std::clamp(delayed_request_.output() - reference_rad_, -max_change, max_change);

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
