#include "control/steering_lag_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace codrive::control {

SteeringLagEstimator::SteeringLagEstimator(const SteeringLagEstimatorParams& params) : params_(params) {
  const auto& p = params_;
  const bool finite = std::isfinite(p.min_s) && std::isfinite(p.max_s) && std::isfinite(p.step_s) &&
                      std::isfinite(p.forgetting_time_s) && std::isfinite(p.min_contrast_1) &&
                      std::isfinite(p.configured_s);
  if (!finite || p.min_s < 0.0 || p.max_s <= p.min_s || p.step_s <= 0.0 || p.forgetting_time_s <= 0.0 ||
      p.min_contrast_1 < 0.0 || p.configured_s < 0.0 || !std::isfinite(p.min_spread_rad) || p.min_spread_rad < 0.0)
    throw InputError("", 0, "steering lag estimator: need 0 <= min_s < max_s, step_s > 0, forgetting_time_s > 0");
  candidates_ = static_cast<std::size_t>(std::floor((p.max_s - p.min_s) / p.step_s + 1e-9)) + 1;
  if (candidates_ < 3 || candidates_ > kMaxCandidates)
    throw InputError("", 0, "steering lag estimator: the grid needs 3 to " + std::to_string(kMaxCandidates) +
                                " candidates, not " + std::to_string(candidates_));
  reset();
}

void SteeringLagEstimator::reset() {
  cost_.fill(0.0);
  weight_ = 0.0;
  head_ = count_ = 0;
  last_meas_t_s_ = -std::numeric_limits<double>::infinity();
  lag_s_ = params_.configured_s;
  converged_ = false;
}

void SteeringLagEstimator::recordCommand(double t_s, double delta_cmd_rad) {
  if (!std::isfinite(t_s) || !std::isfinite(delta_cmd_rad)) return;
  if (count_ > 0 && t_s <= cmd_t_s_[(head_ + kHistory - 1) % kHistory]) return;  // time went back
  cmd_t_s_[head_] = t_s;
  cmd_rad_[head_] = delta_cmd_rad;
  head_ = (head_ + 1) % kHistory;
  count_ = std::min(count_ + 1, kHistory);
}

bool SteeringLagEstimator::commandAt(double t_s, double& delta_cmd_rad) const {
  // newest first: the lags are short against the history
  for (std::size_t i = 1; i <= count_; ++i) {
    const std::size_t slot = (head_ + kHistory - i) % kHistory;
    if (cmd_t_s_[slot] <= t_s) {
      delta_cmd_rad = cmd_rad_[slot];
      return true;
    }
  }
  return false;
}

void SteeringLagEstimator::observe(double t_meas_s, double delta_rad) {
  if (!std::isfinite(t_meas_s) || !std::isfinite(delta_rad) || t_meas_s <= last_meas_t_s_) return;
  // every candidate needs its command: skip until the history reaches back far enough
  double oldest = 0.0;
  if (!commandAt(t_meas_s - (params_.min_s + (candidates_ - 1) * params_.step_s), oldest)) return;
  const double dt = std::isfinite(last_meas_t_s_) ? std::min(t_meas_s - last_meas_t_s_, 0.1) : 0.0;
  last_meas_t_s_ = t_meas_s;
  const double keep = std::exp(-dt / params_.forgetting_time_s);
  weight_ = keep * weight_ + 1.0;
  for (std::size_t j = 0; j < candidates_; ++j) {
    double cmd = 0.0;
    commandAt(t_meas_s - (params_.min_s + j * params_.step_s), cmd);
    const double e = delta_rad - cmd;
    cost_[j] = keep * cost_[j] + e * e;
  }
  updateEstimate();
}

void SteeringLagEstimator::updateEstimate() {
  const auto first = cost_.begin(), last = cost_.begin() + candidates_;
  const std::size_t best = static_cast<std::size_t>(std::min_element(first, last) - first);
  const double worst = *std::max_element(first, last);
  const double c0 = cost_[best];
  const double spread = worst - c0;
  converged_ = spread > params_.min_contrast_1 * std::max(c0, 1e-300) &&
               spread > weight_ * params_.min_spread_rad * params_.min_spread_rad;
  if (!converged_) {
    lag_s_ = params_.configured_s;
    return;
  }
  // parabola through the best candidate and its neighbours (at the grid's ends: the end itself)
  double offset = 0.0;
  if (best > 0 && best + 1 < candidates_) {
    const double cm = cost_[best - 1], cp = cost_[best + 1];
    const double curvature = cm - 2.0 * c0 + cp;
    if (curvature > 0.0) offset = std::clamp(0.5 * (cm - cp) / curvature, -0.5, 0.5);
  }
  lag_s_ = params_.min_s + (static_cast<double>(best) + offset) * params_.step_s;
}

}  // namespace codrive::control
