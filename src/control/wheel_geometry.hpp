#pragma once
// Where the wheels sit on the body, and the wheel-centre speeds that follow from the body motion.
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

}  // namespace codrive::control
