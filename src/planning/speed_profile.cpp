#include "planning/speed_profile.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::planning {

SpeedProfile centreLineSpeedProfile(const model::VehicleParams& p, const PathSamples& path, double vmax_mps) {
  const int n = path.size();
  const double g = model::VehicleParams::kGravity_mps2;
  // usable friction coefficient: the axle with less grip limits the car
  const double grip = p.ellipse_lambda * std::min(p.tyre_front.d_1, p.tyre_rear.d_1);
  const double m = p.mass_kg;
  auto total_grip = [&](double v) { return grip * (g + p.lift_coeff_ns2pm2 * v * v / m); };  // [m/s^2]
  // Top speed: where the drive force (torque, power and grip limited) meets the resistances.
  auto drive_surplus = [&](double v) {
    const double drive = std::min({2.0 * p.fm_max_n, p.power_max_w / std::max(v, 1.0), total_grip(v) * m});
    return drive - p.rolling_resistance_n - p.drag_coeff_ns2pm2 * v * v;
  };
  double lo = 0.0, hi = 200.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (drive_surplus(mid) > 0.0 ? lo : hi) = mid;
  }
  const double v_cap = std::min(vmax_mps, lo);

  std::vector<double> v(n);
  for (int k = 0; k < n; ++k) {
    const double k_abs = std::abs(path.kappa_radpm[k]);
    const double den = k_abs - grip * p.lift_coeff_ns2pm2 / m;  // v^2 |kappa| = grip (g + C_l v^2 / m)
    v[k] = den > 1e-9 ? std::min(v_cap, std::sqrt(grip * g / den)) : v_cap;
  }
  auto long_budget = [&](double vk, int k) {  // acceleration left by the lateral demand
    const double ay = vk * vk * std::abs(path.kappa_radpm[k]);
    const double a = total_grip(vk);
    return std::sqrt(std::max(0.0, a * a - ay * ay));
  };
  const double ds = path.ds_m;
  // Two sweeps around the closed loop settle the periodic profile.
  for (int sweep = 0; sweep < 2 * n; ++sweep) {
    const int k = sweep % n, k1 = (k + 1) % n;
    const double vk = v[k];
    const double resist = (p.rolling_resistance_n + p.drag_coeff_ns2pm2 * vk * vk) / m;
    const double motor = std::min(2.0 * p.fm_max_n, p.power_max_w / std::max(vk, 1.0)) / m;
    const double a = std::max(0.0, std::min(long_budget(vk, k), motor) - resist);
    v[k1] = std::min(v[k1], std::sqrt(vk * vk + 2.0 * a * ds));
  }
  for (int sweep = 0; sweep < 2 * n; ++sweep) {
    const int k1 = (n - 1 - sweep % n + n) % n, k = (k1 - 1 + n) % n;
    const double vk1 = v[k1];
    const double resist = (p.rolling_resistance_n + p.drag_coeff_ns2pm2 * vk1 * vk1) / m;
    const double regen = std::min(-2.0 * p.fm_min_n, p.power_max_w / std::max(vk1, 1.0)) / m;
    const double b = std::min(long_budget(vk1, k1), regen) + resist;
    v[k] = std::min(v[k], std::sqrt(vk1 * vk1 + 2.0 * b * ds));
  }
  SpeedProfile out;
  out.vx_mps = v;
  out.ax_mps2.resize(n);
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    out.ax_mps2[k] = (v[k1] * v[k1] - v[k] * v[k]) / (2.0 * ds);
    out.lap_time_s += 2.0 * ds / (v[k] + v[k1]);
  }
  return out;
}

}  // namespace codrive::planning
