#include "core/periodic_spline.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/angles.hpp"

namespace codrive::core {
namespace {

void checkArguments(const std::vector<double>& t, const std::vector<double>& y, double period) {
  const std::size_t n = t.size();
  if (n < 3) throw std::invalid_argument("PeriodicSpline: at least 3 knots are needed");
  if (y.size() != n) throw std::invalid_argument("PeriodicSpline: knots and values differ in size");
  if (!std::isfinite(period) || period <= 0.0)
    throw std::invalid_argument("PeriodicSpline: period must be finite and positive");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument("PeriodicSpline: non-finite knot or value");
    if (i + 1 < n && !(t[i + 1] > t[i]))
      throw std::invalid_argument("PeriodicSpline: knots must be strictly increasing");
  }
  if (!(t[n - 1] < t[0] + period))
    throw std::invalid_argument("PeriodicSpline: knots must lie within one period");
}

}  // namespace

double PeriodicSpline::lambdaForWavelength(double wavelength) {
  const double q = wavelength / kTwoPi;
  return q * q * q * q;
}

PeriodicSpline PeriodicSpline::interpolate(const std::vector<double>& knots,
                                           const std::vector<double>& values, double period) {
  return smooth(knots, values, period, 0.0);
}

PeriodicSpline PeriodicSpline::smooth(const std::vector<double>& knots,
                                      const std::vector<double>& values, double period,
                                      double lambda, const std::vector<double>& weights) {
  checkArguments(knots, values, period);
  if (!std::isfinite(lambda) || lambda < 0.0)
    throw std::invalid_argument("PeriodicSpline: lambda must be finite and >= 0");
  const std::size_t n = knots.size();
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i)
    h[i] = (i + 1 < n ? knots[i + 1] : knots[0] + period) - knots[i];

  std::vector<double> w(weights);
  if (w.empty()) {
    w.resize(n);
    for (std::size_t i = 0; i < n; ++i) w[i] = 0.5 * (h[(i + n - 1) % n] + h[i]);
  }
  if (w.size() != n) throw std::invalid_argument("PeriodicSpline: weights differ in size");
  for (double wi : w)
    if (!std::isfinite(wi) || wi <= 0.0)
      throw std::invalid_argument("PeriodicSpline: weights must be finite and positive");

  // Continuity of f' at knot i:  (M a)_i = (R c)_i  with c the second derivatives,
  // M cyclic tridiagonal (1/h_{i-1}, -(1/h_{i-1} + 1/h_i), 1/h_i), R cyclic tridiagonal
  // (h_{i-1}/6, (h_{i-1} + h_i)/3, h_i/6). Smoothing: a = y - lambda W^-1 M c and
  // (R + lambda M W^-1 M) c = M y. Triplets sum, so small n (wrapping neighbours) stays exact.
  using Sparse = Eigen::SparseMatrix<double>;
  std::vector<Eigen::Triplet<double>> m_entries, r_entries;
  m_entries.reserve(3 * n);
  r_entries.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
    const int ii = static_cast<int>(i);
    m_entries.emplace_back(ii, static_cast<int>(prev), 1.0 / h[prev]);
    m_entries.emplace_back(ii, ii, -(1.0 / h[prev] + 1.0 / h[i]));
    m_entries.emplace_back(ii, static_cast<int>(next), 1.0 / h[i]);
    r_entries.emplace_back(ii, static_cast<int>(prev), h[prev] / 6.0);
    r_entries.emplace_back(ii, ii, (h[prev] + h[i]) / 3.0);
    r_entries.emplace_back(ii, static_cast<int>(next), h[i] / 6.0);
  }
  const int ni = static_cast<int>(n);
  Sparse m(ni, ni), r(ni, ni);
  m.setFromTriplets(m_entries.begin(), m_entries.end());
  r.setFromTriplets(r_entries.begin(), r_entries.end());
  Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(values.data(), ni);
  Eigen::VectorXd w_inv(ni);
  for (int i = 0; i < ni; ++i) w_inv[i] = 1.0 / w[static_cast<std::size_t>(i)];

  Sparse a_matrix = r;
  if (lambda > 0.0) {
    Sparse mw = m * w_inv.asDiagonal();
    a_matrix += lambda * Sparse(mw * m);
  }
  Eigen::SimplicialLDLT<Sparse> solver(a_matrix);
  if (solver.info() != Eigen::Success)
    throw std::invalid_argument("PeriodicSpline: singular system (degenerate knots)");
  const Eigen::VectorXd c = solver.solve(m * y);
  const Eigen::VectorXd a = lambda > 0.0 ? Eigen::VectorXd(y - lambda * w_inv.cwiseProduct(m * c)) : y;

  PeriodicSpline s;
  s.t_ = knots;
  s.period_ = period;
  s.segments_per_unit_ = static_cast<double>(n) / period;
  s.a_.resize(n);
  s.b_.resize(n);
  s.c_.resize(n);
  s.d_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    const int i0 = static_cast<int>(i), i1 = static_cast<int>(next);
    s.a_[i] = a[i0];
    s.b_[i] = (a[i1] - a[i0]) / h[i] - h[i] * (2.0 * c[i0] + c[i1]) / 6.0;
    s.c_[i] = 0.5 * c[i0];
    s.d_[i] = (c[i1] - c[i0]) / (6.0 * h[i]);
  }
  return s;
}

PeriodicSpline::Location PeriodicSpline::locate(double t) const {
  const std::size_t n = t_.size();
  const double tw = t_[0] + wrapPeriodic(t - t_[0], period_);
  // Knots are usually close to uniform: guess the segment, walk at most a step or two.
  std::size_t i = std::min(n - 1, static_cast<std::size_t>((tw - t_[0]) * segments_per_unit_));
  int walks = 0;
  while (walks < 3) {
    if (t_[i] > tw) {
      --i;  // t_[0] <= tw, so i > 0 here
    } else if (i + 1 < n && t_[i + 1] <= tw) {
      ++i;
    } else {
      return {i, tw - t_[i]};
    }
    ++walks;
  }
  const auto it = std::upper_bound(t_.begin(), t_.end(), tw);
  i = static_cast<std::size_t>(it - t_.begin()) - 1;
  return {i, tw - t_[i]};
}

PeriodicSpline::Sample PeriodicSpline::evaluate(const Location& loc) const {
  const std::size_t i = loc.segment;
  const double u = loc.u;
  Sample s;
  s.f = a_[i] + u * (b_[i] + u * (c_[i] + u * d_[i]));
  s.df = b_[i] + u * (2.0 * c_[i] + 3.0 * u * d_[i]);
  s.d2f = 2.0 * c_[i] + 6.0 * u * d_[i];
  s.d3f = 6.0 * d_[i];
  return s;
}

double PeriodicSpline::value(double t) const {
  const Location loc = locate(t);
  const std::size_t i = loc.segment;
  const double u = loc.u;
  return a_[i] + u * (b_[i] + u * (c_[i] + u * d_[i]));
}

}  // namespace codrive::core
