#pragma once
// Where the wheels sit on the body, and the wheel-centre speeds that follow from the body motion.
#include <algorithm>
#include <cmath>

#include "control/unset.hpp"
#include "core/signals.hpp"

namespace codrive::control {

/// Wheel positions relative to the centre of gravity (x forward, y left).
struct WheelGeometry {
  double lf_m = kUnset;           ///< CoG to front axle
  double lr_m = kUnset;           ///< CoG to rear axle
  double track_width_m = kUnset;  ///< left-right wheel distance (same front and rear)
};

/// Velocity of each wheel centre along that wheel's heading (front wheels steered by delta,
/// rear wheels straight), from the body-frame velocities of the centre of gravity. This is the
/// ground speed the slip ratio of each wheel is measured against. Order FL, FR, RL, RR.
WheelArray wheelGroundSpeeds(double vx_mps, double vy_mps, double r_radps, double delta_rad,
                             const WheelGeometry& geometry);

/// A wheel's slip ratio from its spin and its ground speed, (omega R - v) / max(|v|, v_min): the
/// plant's kinematic definition, and what the traction control measures on the estimate.
inline double wheelSlipRatio_1(double omega_radps, double ground_speed_mps, double wheel_radius_m,
                               double slip_speed_min_mps) {
  const double scale_mps = std::max(std::abs(ground_speed_mps), slip_speed_min_mps);
  return (omega_radps * wheel_radius_m - ground_speed_mps) / scale_mps;
}

}  // namespace codrive::control
