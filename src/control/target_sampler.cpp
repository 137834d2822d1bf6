#include "control/target_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace codrive::control {
namespace {

bool allFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

void copyInto(std::vector<double>& dst, const std::vector<double>& src) {
  dst.assign(src.begin(), src.end());  // keeps capacity: no allocation when it fits
}

double lerp(const std::vector<double>& v, std::size_t i, double w) {
  return v[i] + w * (v[i + 1] - v[i]);
}

}  // namespace

TargetSampler::TargetSampler(const TargetSamplerParams& params, std::size_t capacity)
    : params_(params) {
  auto ok = [](double v) { return std::isfinite(v) && v >= 0.0 && v < 1e3; };
  if (!ok(params.delay_shift_s) || !ok(params.fallback_decel_mps2) ||
      !ok(params.fallback_stop_speed_mps)) {
    throw InputError("", 0, "target sampler: parameters must be finite and >= 0");
  }
  for (auto* v : {&trajectory_.t_s, &trajectory_.ax_mps2, &trajectory_.vx_mps,
                  &trajectory_.r_radps, &trajectory_.delta_rad, &trajectory_.ddelta_radps,
                  &trajectory_.fm_n, &trajectory_.mtv_nm}) {
    v->reserve(capacity);
  }
}

bool TargetSampler::setTrajectory(const TargetTrajectory& tr) {
  const std::size_t n = tr.t_s.size();
  const bool same_length = tr.ax_mps2.size() == n && tr.vx_mps.size() == n &&
                           tr.r_radps.size() == n && tr.delta_rad.size() == n &&
                           tr.ddelta_radps.size() == n &&
                           (tr.fm_n.size() == n || tr.fm_n.empty()) &&
                           (tr.mtv_nm.size() == n || tr.mtv_nm.empty());
  if (!same_length) return false;
  if (!allFinite(tr.t_s) || !allFinite(tr.ax_mps2) || !allFinite(tr.vx_mps) ||
      !allFinite(tr.r_radps) || !allFinite(tr.delta_rad) || !allFinite(tr.ddelta_radps) ||
      !allFinite(tr.fm_n) || !allFinite(tr.mtv_nm)) {
    return false;
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(tr.t_s[i] > tr.t_s[i - 1])) return false;
  }
  copyInto(trajectory_.t_s, tr.t_s);
  copyInto(trajectory_.ax_mps2, tr.ax_mps2);
  copyInto(trajectory_.vx_mps, tr.vx_mps);
  copyInto(trajectory_.r_radps, tr.r_radps);
  copyInto(trajectory_.delta_rad, tr.delta_rad);
  copyInto(trajectory_.ddelta_radps, tr.ddelta_radps);
  // The planner's virtual inputs are optional for the full LLC: missing means zero.
  if (tr.fm_n.empty()) trajectory_.fm_n.assign(n, 0.0); else copyInto(trajectory_.fm_n, tr.fm_n);
  if (tr.mtv_nm.empty()) trajectory_.mtv_nm.assign(n, 0.0);
  else copyInto(trajectory_.mtv_nm, tr.mtv_nm);
  cursor_ = 0;
  return true;
}

void TargetSampler::clear() {
  for (auto* v : {&trajectory_.t_s, &trajectory_.ax_mps2, &trajectory_.vx_mps,
                  &trajectory_.r_radps, &trajectory_.delta_rad, &trajectory_.ddelta_radps,
                  &trajectory_.fm_n, &trajectory_.mtv_nm}) {
    v->clear();
  }
  cursor_ = 0;
}

LlcTargets TargetSampler::fallback(double vx_mps) const {
  const double v = std::isfinite(vx_mps) ? vx_mps : 0.0;
  LlcTargets out;
  out.fallback = true;
  // Brake at the configured rate, fading out near standstill so the car stops without
  // reversing; the fade is linear in speed, which keeps the target continuous.
  const double fade = params_.fallback_stop_speed_mps > 0.0
                          ? std::clamp(v / params_.fallback_stop_speed_mps, 0.0, 1.0)
                          : (v > 0.0 ? 1.0 : 0.0);
  out.ax_mps2 = -params_.fallback_decel_mps2 * fade;
  out.vx_mps = std::max(v, 0.0);
  if (trajectory_.empty()) return out;  // straight ahead, zero yaw rate

  // Keep the last planned path curvature: r = v * r_last / v_last, steering held.
  const std::size_t last = trajectory_.size() - 1;
  const double v_last = trajectory_.vx_mps[last];
  const double r_last = trajectory_.r_radps[last];
  const double v_floor_mps = 0.5;  // a near-standstill end sample has no meaningful curvature
  const double curvature_1pm =
      std::abs(v_last) > v_floor_mps ? r_last / v_last : r_last / std::copysign(v_floor_mps, v_last);
  out.r_radps = std::max(v, 0.0) * curvature_1pm;
  out.delta_rad = trajectory_.delta_rad[last];
  out.ddelta_radps = 0.0;
  return out;
}

LlcTargets TargetSampler::sample(double t_s, double vx_mps, double delay_shift_s) {
  if (trajectory_.empty() || !std::isfinite(t_s)) return fallback(vx_mps);
  const double t = t_s + (std::isfinite(delay_shift_s) ? std::max(delay_shift_s, 0.0) : params_.delay_shift_s);
  const std::size_t n = trajectory_.size();
  const auto& ts = trajectory_.t_s;
  if (t > ts[n - 1]) return fallback(vx_mps);

  LlcTargets out;
  if (n == 1 || t <= ts[0]) {
    // Before the first sample (trajectory stamped slightly ahead): hold the first sample.
    out.ax_mps2 = trajectory_.ax_mps2[0];
    out.vx_mps = trajectory_.vx_mps[0];
    out.r_radps = trajectory_.r_radps[0];
    out.delta_rad = trajectory_.delta_rad[0];
    out.ddelta_radps = trajectory_.ddelta_radps[0];
    out.fm_n = trajectory_.fm_n[0];
    out.mtv_nm = trajectory_.mtv_nm[0];
    return out;
  }
  // Segment search from the last position: forward in normal operation, restart if time went back.
  if (cursor_ >= n - 1 || ts[cursor_] > t) cursor_ = 0;
  while (cursor_ + 1 < n - 1 && ts[cursor_ + 1] < t) ++cursor_;
  const std::size_t i = cursor_;
  const double w = (t - ts[i]) / (ts[i + 1] - ts[i]);
  out.ax_mps2 = lerp(trajectory_.ax_mps2, i, w);
  out.vx_mps = lerp(trajectory_.vx_mps, i, w);
  out.r_radps = lerp(trajectory_.r_radps, i, w);
  out.delta_rad = lerp(trajectory_.delta_rad, i, w);
  out.ddelta_radps = lerp(trajectory_.ddelta_radps, i, w);
  out.fm_n = lerp(trajectory_.fm_n, i, w);
  out.mtv_nm = lerp(trajectory_.mtv_nm, i, w);
  return out;
}

}  // namespace codrive::control
