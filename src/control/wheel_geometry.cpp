#include "control/wheel_geometry.hpp"

#include <cmath>

namespace codrive::control {

WheelArray wheelGroundSpeeds(double vx_mps, double vy_mps, double r_radps, double delta_rad,
                             const WheelGeometry& geometry) {
  const double half_track_m = 0.5 * geometry.track_width_m;
  const double x_m[4] = {geometry.lf_m, geometry.lf_m, -geometry.lr_m, -geometry.lr_m};
  const double y_m[4] = {half_track_m, -half_track_m, half_track_m, -half_track_m};
  const double cos_delta = std::cos(delta_rad);
  const double sin_delta = std::sin(delta_rad);
  WheelArray speed_mps{};
  for (int i = 0; i < 4; ++i) {
    // Rigid-body velocity of the wheel centre: v + r x p.
    const double vx_i = vx_mps - r_radps * y_m[i];
    const double vy_i = vy_mps + r_radps * x_m[i];
    const bool steered = i == kFL || i == kFR;
    speed_mps[i] = steered ? vx_i * cos_delta + vy_i * sin_delta : vx_i;
  }
  return speed_mps;
}

}  // namespace codrive::control
