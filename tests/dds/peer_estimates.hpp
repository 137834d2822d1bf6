#pragma once
// The loopback tests' stream of estimates: the k-th has every field a function of k, so a
// reader tells that it arrived intact and which it was.
#include "core/signals.hpp"

namespace codrive::test {

/// How long before its send an estimate holds (its stamp against its send time).
constexpr double kEstimateAge_s = 0.0005;

inline VehicleState estimateNumber(int k, double t_s) {
  VehicleState x;
  x.t_s = t_s;
  x.x_m = k, x.y_m = -0.5 * k, x.psi_rad = 1e-3 * k, x.vx_mps = 10.0 + k, x.vy_mps = -k;
  x.r_radps = 0.25 * k, x.ax_mps2 = 2.0 * k, x.ay_mps2 = 3.0 * k, x.delta_rad = 1e-4 * k, x.ddelta_radps = -1e-4 * k;
  x.omega_radps = {1.0 * k, 2.0 * k, 3.0 * k, 4.0 * k};
  return x;
}

}  // namespace codrive::test
