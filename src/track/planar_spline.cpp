#include "track/planar_spline.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace codrive::track {
namespace {

// 5-point Gauss-Legendre on [0, 1]: exact for polynomials of degree 9; the speed of a cubic
// segment is smooth, so segment lengths come out to ~1e-12 relative.
constexpr std::array<double, 5> kNodes = {0.0469100770306680, 0.2307653449471585, 0.5,
                                          0.7692346550528415, 0.9530899229693320};
constexpr std::array<double, 5> kWeights = {0.1184634425280945, 0.2393143352496832,
                                            0.2844444444444444, 0.2393143352496832,
                                            0.1184634425280945};

}  // namespace

Eigen::Vector2d PlanarSpline::position(double t) const {
  const auto loc = x.locate(t);
  return {x.evaluate(loc).f, y.evaluate(loc).f};
}

Eigen::Vector2d PlanarSpline::derivative(double t) const {
  const auto loc = x.locate(t);
  return {x.evaluate(loc).df, y.evaluate(loc).df};
}

double PlanarSpline::partialLength(std::size_t i, double u) const {
  double sum = 0.0;
  for (std::size_t k = 0; k < kNodes.size(); ++k) {
    const core::PeriodicSpline::Location loc{i, kNodes[k] * u};
    sum += kWeights[k] * std::hypot(x.evaluate(loc).df, y.evaluate(loc).df);
  }
  return sum * u;
}

double PlanarSpline::segmentLength(std::size_t i) const {
  const auto& t = x.knots();
  const double h = (i + 1 < t.size() ? t[i + 1] : t[0] + period()) - t[i];
  return partialLength(i, h);
}

std::vector<double> PlanarSpline::cumulativeLengths() const {
  std::vector<double> cum(size() + 1, 0.0);
  for (std::size_t i = 0; i < size(); ++i) cum[i + 1] = cum[i] + segmentLength(i);
  return cum;
}

double PlanarSpline::arcLengthAt(double t, const std::vector<double>& cumulative) const {
  const auto loc = x.locate(t);
  return cumulative[loc.segment] + partialLength(loc.segment, loc.u);
}

double PlanarSpline::parameterAtArcLength(double sigma,
                                          const std::vector<double>& cumulative) const {
  const auto& t = x.knots();
  const std::size_t n = size();
  sigma = std::clamp(sigma, 0.0, cumulative[n]);
  std::size_t i = static_cast<std::size_t>(
      std::upper_bound(cumulative.begin(), cumulative.end(), sigma) - cumulative.begin());
  i = std::min(n, std::max<std::size_t>(i, 1)) - 1;
  const double h = (i + 1 < n ? t[i + 1] : t[0] + period()) - t[i];
  const double target = sigma - cumulative[i];
  const double seg = cumulative[i + 1] - cumulative[i];
  double u = seg > 0.0 ? h * target / seg : 0.0;
  for (int it = 0; it < 20; ++it) {
    const core::PeriodicSpline::Location loc{i, u};
    const double speed = std::hypot(x.evaluate(loc).df, y.evaluate(loc).df);
    if (!(speed > 0.0)) break;
    const double step = (partialLength(i, u) - target) / speed;
    u = std::clamp(u - step, 0.0, h);
    if (std::abs(step) < 1e-13 * (1.0 + h)) break;
  }
  return t[i] + u;
}

double PlanarSpline::closestParameter(const Eigen::Vector2d& p) const {
  const auto& t = x.knots();
  std::size_t best = 0;
  double best_d2 = INFINITY;
  for (std::size_t i = 0; i < size(); ++i) {
    const double d2 = (Eigen::Vector2d(x.knotValue(i), y.knotValue(i)) - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  double s = t[best];
  for (int it = 0; it < 50; ++it) {
    const auto loc = x.locate(s);
    const auto X = x.evaluate(loc), Y = y.evaluate(loc);
    const Eigen::Vector2d d(X.f - p.x(), Y.f - p.y()), r1(X.df, Y.df), r2(X.d2f, Y.d2f);
    const double g = d.dot(r1), hess = r1.squaredNorm() + d.dot(r2);
    double step = hess > 1e-12 ? -g / hess : -g;
    const double max_step = 0.5 * (t.size() > 1 ? t[1] - t[0] : period());
    step = std::clamp(step, -max_step, max_step);
    s += step;
    if (std::abs(step) < 1e-12 * (1.0 + period())) break;
  }
  return t[0] + std::fmod(std::fmod(s - t[0], period()) + period(), period());
}

}  // namespace codrive::track
