#pragma once
// Steering actuator: the requested road-wheel angle passes a rate limit (motor speed) and a
// second-order position response (rack and column compliance), and ends at the rack end stops.
// The steering-shaft sensor reads the resulting angle and rate. The dead time before the
// actuator (bus and its controller) is not here: it is the LLC -> steering link's delay.
#include "sim/car/car_params.hpp"

namespace codrive::sim {

class SteeringActuator {
 public:
  explicit SteeringActuator(const SteeringParams& params);

  void reset(double angle_rad = 0.0);
  /// Advances by dt_s with request_rad (as it arrives at the actuator).
  void step(double request_rad, double dt_s);

  double angle_rad() const { return angle_rad_; }       ///< shaft sensor: road-wheel angle
  double rate_radps() const { return rate_radps_; }     ///< shaft sensor: its rate
  double reference_rad() const { return reference_rad_; }  ///< rate-limited request

 private:
  SteeringParams params_;
  double reference_rad_ = 0.0;
  double angle_rad_ = 0.0;
  double rate_radps_ = 0.0;
};

}  // namespace codrive::sim
