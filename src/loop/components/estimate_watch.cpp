#include "loop/components/estimate_watch.hpp"

#include <cmath>

namespace codrive::sim {

VehicleState movedOn(const VehicleState& x, double dt_s) {
  // body velocity held, heading turning at r: the world displacement is the body velocity
  // rotated by the mean of the heading over the arc, times the chord's share of the arc
  const double turn = x.r_radps * dt_s;
  const double chord = std::abs(turn) < 1e-6 ? 1.0 - turn * turn / 24.0 : 2.0 * std::sin(0.5 * turn) / turn;
  const double psi_mid = x.psi_rad + 0.5 * turn;
  VehicleState y = x;
  y.t_s = x.t_s + dt_s;
  y.x_m += chord * dt_s * (x.vx_mps * std::cos(psi_mid) - x.vy_mps * std::sin(psi_mid));
  y.y_m += chord * dt_s * (x.vx_mps * std::sin(psi_mid) + x.vy_mps * std::cos(psi_mid));
  y.psi_rad += turn;
  return y;
}

double EstimateWatch::update(const VehicleState& estimate) {
  VehicleState e = estimate;
  e.x_m -= offset_x_m_;
  e.y_m -= offset_y_m_;
  if (!has_ || !(estimate.t_s > trusted_.t_s)) {
    if (!has_) trusted_ = e;
    has_ = true;
    return 0.0;
  }
  const VehicleState expected = movedOn(trusted_, e.t_s - trusted_.t_s);
  const double dx = e.x_m - expected.x_m, dy = e.y_m - expected.y_m;
  const double jump_m = std::hypot(dx, dy);
  if (jump_m > jump_m_) {
    // kept out of this and every later estimate: the car did not move, its localisation did
    offset_x_m_ += dx;
    offset_y_m_ += dy;
    e.x_m -= dx;
    e.y_m -= dy;
  }
  trusted_ = e;
  return jump_m;
}

}  // namespace codrive::sim
