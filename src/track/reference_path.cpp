#include "track/reference_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.hpp"
#include "track/polyline.hpp"

namespace codrive::track {
namespace {

constexpr int kMaxNewtonIterations = 40;
constexpr double kStepTolerance_m = 1e-10;
constexpr std::size_t kMaxGlobalCandidates = 8;
constexpr double kLineSearchFrom_m = 1e-3;

}  // namespace

ReferencePath::ReferencePath(std::string name, core::PeriodicSpline x, core::PeriodicSpline y,
                             core::PeriodicSpline width_left, core::PeriodicSpline width_right)
    : name_(std::move(name)),
      x_(std::move(x)),
      y_(std::move(y)),
      width_left_(std::move(width_left)),
      width_right_(std::move(width_right)),
      length_(x_.period()) {
  const auto& k = x_.knots();
  samples_.reserve(k.size());
  for (std::size_t i = 0; i < k.size(); ++i) {
    samples_.emplace_back(x_.knotValue(i), y_.knotValue(i));
    const double next = i + 1 < k.size() ? k[i + 1] : length_;
    max_knot_gap_m_ = std::max(max_knot_gap_m_, next - k[i]);
  }
  clockwise_ = signedArea(samples_) < 0.0;
}

double ReferencePath::wrap(double s) const { return core::wrapPeriodic(s, length_); }

double ReferencePath::deltaS(double s_from, double s_to) const {
  double d = wrap(s_to - s_from);
  if (d > 0.5 * length_) d -= length_;
  return d;
}

Eigen::Vector2d ReferencePath::position(double s) const {
  const auto loc = x_.locate(s);
  return {x_.evaluate(loc).f, y_.evaluate(loc).f};
}

double ReferencePath::heading(double s) const {
  const auto loc = x_.locate(s);
  return std::atan2(y_.evaluate(loc).df, x_.evaluate(loc).df);
}

double ReferencePath::curvature(double s) const {
  const auto loc = x_.locate(s);
  const auto X = x_.evaluate(loc), Y = y_.evaluate(loc);
  const double speed = std::hypot(X.df, Y.df);
  return (X.df * Y.d2f - Y.df * X.d2f) / (speed * speed * speed);
}

double ReferencePath::curvatureDerivative(double s) const {
  const auto loc = x_.locate(s);
  const auto X = x_.evaluate(loc), Y = y_.evaluate(loc);
  const double v2 = X.df * X.df + Y.df * Y.df, v = std::sqrt(v2);
  const double cross = X.df * Y.d2f - Y.df * X.d2f;
  const double dcross = X.df * Y.d3f - Y.df * X.d3f;
  const double dv2 = 2.0 * (X.df * X.d2f + Y.df * Y.d2f);
  // kappa = cross / v^3; d/dt, then d/ds = (d/dt) / v.
  const double dkappa_dt = dcross / (v2 * v) - 1.5 * cross * dv2 / (v2 * v2 * v);
  return dkappa_dt / v;
}

double ReferencePath::widthLeft(double s) const { return width_left_.value(s); }
double ReferencePath::widthRight(double s) const { return width_right_.value(s); }

Eigen::Vector2d ReferencePath::toCartesian(double s, double n) const {
  const auto loc = x_.locate(s);
  const auto X = x_.evaluate(loc), Y = y_.evaluate(loc);
  const double inv = 1.0 / std::hypot(X.df, Y.df);
  return {X.f - n * Y.df * inv, Y.f + n * X.df * inv};
}

bool ReferencePath::refine(const Eigen::Vector2d& p, double& s) const {
  // Damped Newton on phi(s) = |r(s) - p|^2 / 2 with a backtracking line search, so it always
  // descends to the local minimum next to s (also where phi is not convex).
  const double max_step = std::min(4.0 * max_knot_gap_m_ + 2.0, 0.25 * length_);
  auto phi = [&](double at) {
    const auto loc = x_.locate(at);
    const double dx = x_.evaluate(loc).f - p.x(), dy = y_.evaluate(loc).f - p.y();
    return 0.5 * (dx * dx + dy * dy);
  };
  for (int it = 0; it < kMaxNewtonIterations; ++it) {
    const auto loc = x_.locate(s);
    const auto X = x_.evaluate(loc), Y = y_.evaluate(loc);
    const double dx = X.f - p.x(), dy = Y.f - p.y();
    const double g = dx * X.df + dy * Y.df;
    const double h = X.df * X.df + Y.df * Y.df + dx * X.d2f + dy * Y.d2f;
    double step = h > 1e-9 ? -g / h : -g;
    step = std::clamp(step, -max_step, max_step);
    if (std::abs(step) < kStepTolerance_m) {
      s = wrap(s);
      return true;
    }
    // Near the minimum Newton converges quadratically and phi only changes by rounding, so
    // the safeguard applies to long steps only.
    if (std::abs(step) > kLineSearchFrom_m) {
      const double phi0 = 0.5 * (dx * dx + dy * dy);
      for (int k = 0; k < 30 && phi(s + step) > phi0 + 1e-4 * g * step; ++k) step *= 0.5;
    }
    s = wrap(s + step);
  }
  return false;
}

FrenetPose ReferencePath::frenet(const Eigen::Vector2d& p, double psi, double s) const {
  const auto loc = x_.locate(s);
  const auto X = x_.evaluate(loc), Y = y_.evaluate(loc);
  const double inv = 1.0 / std::hypot(X.df, Y.df);
  const double tx = X.df * inv, ty = Y.df * inv;
  FrenetPose pose;
  pose.s_m = s;
  pose.n_m = -(p.x() - X.f) * ty + (p.y() - Y.f) * tx;
  pose.mu_rad = core::wrapAngle(psi - std::atan2(ty, tx));
  return pose;
}

FrenetPose ReferencePath::project(double x, double y, double psi) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(x) || !std::isfinite(y)) return {nan, nan, nan};
  const Eigen::Vector2d p(x, y);
  const std::size_t n = samples_.size();
  // Nearest knot, then every local minimum of the knot distance that could hide a closer
  // foot point (within two knot gaps of the best), each refined.
  double best_d2 = INFINITY;
  std::size_t nearest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d2 = (samples_[i] - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      nearest = i;
    }
  }
  const double reach = std::sqrt(best_d2) + 2.0 * max_knot_gap_m_;
  const double reach2 = reach * reach;
  std::size_t candidates[kMaxGlobalCandidates];
  std::size_t count = 0;
  for (std::size_t i = 0; i < n && count < kMaxGlobalCandidates; ++i) {
    const double d2 = (samples_[i] - p).squaredNorm();
    if (d2 > reach2) continue;
    if (d2 <= (samples_[(i + n - 1) % n] - p).squaredNorm() &&
        d2 < (samples_[(i + 1) % n] - p).squaredNorm())
      candidates[count++] = i;
  }
  double best_s = 0.0, best = INFINITY;
  const auto& k = x_.knots();
  for (std::size_t c = 0; c < count; ++c) {
    double s = k[candidates[c]];
    refine(p, s);
    const double d2 = (position(s) - p).squaredNorm();
    if (d2 < best) {
      best = d2;
      best_s = s;
    }
  }
  if (count == 0) {  // a plateau of equal distances (p at the centre of a circle)
    best_s = k[nearest];
    refine(p, best_s);
  }
  return frenet(p, psi, best_s);
}

FrenetPose ReferencePath::project(double x, double y, double psi, double s_guess) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(x) || !std::isfinite(y)) return {nan, nan, nan};
  if (!std::isfinite(s_guess)) return project(x, y, psi);
  const Eigen::Vector2d p(x, y);
  double s = wrap(s_guess);
  if (!refine(p, s)) return project(x, y, psi);
  return frenet(p, psi, s);
}

}  // namespace codrive::track
