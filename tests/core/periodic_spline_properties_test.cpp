// Property tests of the periodic cubic spline on random smooth periodic functions (seeded
// trigonometric polynomials) and random non-uniform knots starting anywhere in the period.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/angles.hpp"
#include "core/periodic_spline.hpp"

namespace codrive::core {
namespace {

/// f(t) = sum_{k=1..4} a_k cos(k w t) + b_k sin(k w t), w = 2 pi / period, and its derivatives.
struct TrigPolynomial {
  double period = 1.0;
  std::vector<double> a, b;
  double derivative(double t, int order) const {
    const double w = kTwoPi / period;
    double sum = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j) {
      const double kw = (j + 1.0) * w, c = std::cos(kw * t), s = std::sin(kw * t), p = std::pow(kw, order);
      switch (order % 4) {
        case 0: sum += p * (a[j] * c + b[j] * s); break;
        case 1: sum += p * (-a[j] * s + b[j] * c); break;
        case 2: sum += p * (-a[j] * c - b[j] * s); break;
        default: sum += p * (a[j] * s - b[j] * c); break;
      }
    }
    return sum;
  }
  /// max |f^(order)| over a fine grid of one period.
  double maxAbs(int order) const {
    double m = 0.0;
    for (int i = 0; i < 4096; ++i) m = std::max(m, std::abs(derivative(period * i / 4096, order)));
    return m;
  }
};

struct Case {
  TrigPolynomial f;
  std::vector<double> knots;
  double max_gap = 0.0;
};

/// Seeded: period 10 .. 200, 40 .. 120 knots with gaps varying by +-40 %, first knot anywhere.
Case randomCase(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), period(10.0, 200.0), jitter(0.6, 1.4);
  std::uniform_int_distribution<int> count(40, 120);
  Case c;
  c.f.period = period(rng);
  for (int k = 1; k <= 4; ++k) {
    c.f.a.push_back(unit(rng) / k);
    c.f.b.push_back(unit(rng) / k);
  }
  const int n = count(rng);
  std::vector<double> gaps(n);
  double total = 0.0;
  for (double& g : gaps) total += (g = jitter(rng));
  double t = c.f.period * 0.5 * (unit(rng) + 1.0);  // the seam at a random place
  for (int i = 0; i < n; ++i) {
    c.knots.push_back(t);
    const double h = gaps[i] * c.f.period / total;
    c.max_gap = std::max(c.max_gap, h);
    t += h;
  }
  return c;
}

PeriodicSpline interpolant(const Case& c) {
  std::vector<double> y;
  for (double t : c.knots) y.push_back(c.f.derivative(t, 0));
  return PeriodicSpline::interpolate(c.knots, y, c.f.period);
}

class RandomPeriodicFunction : public ::testing::TestWithParam<unsigned> {};

TEST_P(RandomPeriodicFunction, ErrorsStayWithinTheCubicSplineBounds) {
  // Hall & Meyer (1976): |f - s| <= 5/384 h^4 M4, |f' - s'| <= 1/24 h^3 M4,
  // |f'' - s''| <= 3/8 h^2 M4 (h the largest knot gap, M4 = max |f''''|).
  const Case c = randomCase(GetParam());
  const PeriodicSpline s = interpolant(c);
  const double h = c.max_gap, m4 = c.f.maxAbs(4);
  double e0 = 0.0, e1 = 0.0, e2 = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const double t = c.knots[0] + c.f.period * (i + 0.5) / 5000;
    const auto v = s.evaluate(t);
    e0 = std::max(e0, std::abs(v.f - c.f.derivative(t, 0)));
    e1 = std::max(e1, std::abs(v.df - c.f.derivative(t, 1)));
    e2 = std::max(e2, std::abs(v.d2f - c.f.derivative(t, 2)));
  }
  EXPECT_LE(e0, 5.0 / 384.0 * std::pow(h, 4) * m4 + 1e-12);
  EXPECT_LE(e1, 1.0 / 24.0 * std::pow(h, 3) * m4 + 1e-12);
  EXPECT_LE(e2, 3.0 / 8.0 * h * h * m4 + 1e-12);
  for (std::size_t i = 0; i < c.knots.size(); ++i)
    EXPECT_NEAR(s.value(c.knots[i]), c.f.derivative(c.knots[i], 0), 1e-12);
}

TEST_P(RandomPeriodicFunction, PeriodicAndContinuousAcrossTheSeam) {
  const Case c = randomCase(GetParam());
  const PeriodicSpline s = interpolant(c);
  std::mt19937 rng(GetParam());
  std::uniform_real_distribution<double> ut(-3.0 * c.f.period, 3.0 * c.f.period);
  const double scale = 1.0 + c.f.period;
  for (int i = 0; i < 200; ++i) {
    const double t = ut(rng);
    const auto v = s.evaluate(t);
    for (int m : {-2, 1, 5}) {
      const auto w = s.evaluate(t + m * c.f.period);
      ASSERT_NEAR(w.f, v.f, 1e-9 * scale);
      ASSERT_NEAR(w.df, v.df, 1e-9 * scale);
      ASSERT_NEAR(w.d2f, v.d2f, 1e-8 * scale);
    }
  }
  // Just before and just after the first knot (the seam between the last and first segment):
  // value, slope and curvature agree to first order in the step.
  const double eps = 1e-9 * c.f.period, t0 = c.knots[0];
  for (double at : {t0, t0 + c.f.period, t0 - 4.0 * c.f.period}) {
    const auto before = s.evaluate(at - eps), after = s.evaluate(at + eps);
    EXPECT_NEAR(before.f, after.f, 2.0 * eps * (std::abs(after.df) + 1.0));
    EXPECT_NEAR(before.df, after.df, 2.0 * eps * (std::abs(after.d2f) + 1.0));
    EXPECT_NEAR(before.d2f, after.d2f, 2.0 * eps * (std::abs(before.d3f) + std::abs(after.d3f) + 1.0));
  }
}

TEST_P(RandomPeriodicFunction, IntegralOfTheSlopeOverAPeriodIsZero) {
  // A closed curve's coordinate returns to its start: the slope integrates to zero exactly
  // (Simpson is exact on each cubic's quadratic slope).
  const Case c = randomCase(GetParam());
  const PeriodicSpline s = interpolant(c);
  double integral = 0.0, total = 0.0;
  for (std::size_t i = 0; i < c.knots.size(); ++i) {
    const double h = (i + 1 < c.knots.size() ? c.knots[i + 1] : c.knots[0] + c.f.period) - c.knots[i];
    const auto d = [&](double u) { return s.evaluate(PeriodicSpline::Location{i, u}).df; };
    integral += h / 6.0 * (d(0.0) + 4.0 * d(0.5 * h) + d(h));
    total += h;
  }
  EXPECT_NEAR(total, c.f.period, 1e-9 * c.f.period);
  EXPECT_NEAR(integral, 0.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomPeriodicFunction, ::testing::Range(1u, 21u));

}  // namespace
}  // namespace codrive::core
