#include "planning/tyre_grip_observer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/bicycle_model.hpp"
#include "planning/grip_observer.hpp"

namespace codrive::planning {

double TyreGripObserver::ratio() const {
  return modelled_ > 0.0 ? measured_ / modelled_ : std::numeric_limits<double>::quiet_NaN();
}

void TyreGripObserver::update(const model::VehicleParams& p, double dt_s, double vx_mps, double vy_mps,
                              double r_radps, double delta_rad, double ax_mps2, double ay_mps2) {
  if (!settings_.enabled) return;
  for (double v : {dt_s, vx_mps, vy_mps, r_radps, delta_rad, ax_mps2, ay_mps2})
    if (!std::isfinite(v)) return;
  if (dt_s <= 0.0) return;
  dt_s = std::min(dt_s, 1.0);
  const double keep = std::exp(-dt_s / settings_.memory_s);
  measured_ *= keep;
  modelled_ *= keep;
  weight_s_ *= keep;
  model::State x = model::State::Zero();
  x(model::X::kVx) = vx_mps;
  x(model::X::kVy) = vy_mps;
  x(model::X::kR) = r_radps;
  x(model::X::kDelta) = delta_rad;
  const model::TyreForcesT<double> f = model::tyreForces(p, x);
  const double modelled_ay = (f.fy_front_n * std::cos(delta_rad) + f.fy_rear_n) / p.mass_kg;
  // the model's tyres' own peak at the speed (D F_N, not the ellipse's usable share lambda D F_N)
  const double peak = gripLimit_mps2(p, vx_mps) / p.ellipse_lambda;
  const bool counts = vx_mps > settings_.min_speed_mps && std::abs(modelled_ay) > settings_.active_share_1 * peak &&
                      std::abs(ax_mps2) < settings_.max_long_share_1 * peak;
  if (counts) {
    measured_ += std::copysign(1.0, modelled_ay) * ay_mps2 * dt_s;
    modelled_ += std::abs(modelled_ay) * dt_s;
    weight_s_ += dt_s;
  }
  if (weight_s_ < settings_.min_weight_s) return;
  const double r = std::max(ratio(), settings_.threshold_ratio_1 / settings_.max_factor_1);
  factor_ = std::clamp(settings_.threshold_ratio_1 / r, 1.0, settings_.max_factor_1);
}

}  // namespace codrive::planning
