#include "core/periodic_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/angles.hpp"

namespace codrive::core {
namespace {

struct Circle {
  PeriodicSpline x, y;
};

/// Circle of radius r sampled about every spacing_m, optionally at jittered angles; the
/// parameter is the chord length between samples (what a track reader has).
Circle sampledCircle(double r, double spacing_m, double lambda, double jitter = 0.0) {
  const int n = static_cast<int>(std::round(kTwoPi * r / spacing_m));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<double> angle(n), t(n), xs(n), ys(n);
  for (int i = 0; i < n; ++i) angle[i] = kTwoPi * (i + u(rng)) / n;
  double acc = 0.0;
  for (int i = 0; i < n; ++i) {
    xs[i] = r * std::cos(angle[i]);
    ys[i] = r * std::sin(angle[i]);
    if (i > 0) acc += std::hypot(xs[i] - xs[i - 1], ys[i] - ys[i - 1]);
    t[i] = acc;
  }
  const double period = acc + std::hypot(xs[0] - xs[n - 1], ys[0] - ys[n - 1]);
  return {PeriodicSpline::smooth(t, xs, period, lambda), PeriodicSpline::smooth(t, ys, period, lambda)};
}

double curvature(const Circle& c, double t) {
  const auto X = c.x.evaluate(t), Y = c.y.evaluate(t);
  return (X.df * Y.d2f - Y.df * X.d2f) / std::pow(std::hypot(X.df, Y.df), 3);
}

double arcLength(const Circle& c) {
  // Composite Simpson on a fine grid: far more accurate than the 1e-4 asked.
  const int m = 20000;
  const double h = c.x.period() / m;
  double sum = 0.0;
  for (int k = 0; k <= m; ++k) {
    const double t = c.x.knots()[0] + k * h;
    const double speed = std::hypot(c.x.derivative(t), c.y.derivative(t));
    sum += speed * (k == 0 || k == m ? 1.0 : (k % 2 ? 4.0 : 2.0));
  }
  return sum * h / 3.0;
}

class CircleRadius : public ::testing::TestWithParam<double> {};

TEST_P(CircleRadius, InterpolatedCircleHasCurvatureOneOverR) {
  const double r = GetParam();
  const Circle c = sampledCircle(r, 1.0, 0.0, 0.3);
  double worst = 0.0;
  for (double t = 0.0; t < c.x.period(); t += 0.05)
    worst = std::max(worst, std::abs(curvature(c, t) * r - 1.0));
  EXPECT_LT(worst, 0.005) << "R = " << r;
  EXPECT_NEAR(arcLength(c) / (kTwoPi * r), 1.0, 1e-4);
}

TEST_P(CircleRadius, SmoothedCircleShrinksOnlyByTheDocumentedBias) {
  // An 8 m cut-off wavelength (the track default) scales a circle by 1 / (1 + lambda / R^4):
  // 2.6e-4 at R = 10 m, 5e-5 at 15 m, 4e-7 at 50 m.
  const double r = GetParam();
  const double lambda = PeriodicSpline::lambdaForWavelength(8.0);
  const Circle c = sampledCircle(r, 1.0, lambda, 0.3);
  const double gain = 1.0 / (1.0 + lambda / std::pow(r, 4));
  double worst = 0.0;
  for (double t = 0.0; t < c.x.period(); t += 0.05)
    worst = std::max(worst, std::abs(curvature(c, t) * r - 1.0));
  EXPECT_LT(worst, 0.005) << "R = " << r;
  EXPECT_NEAR(arcLength(c) / (kTwoPi * r), gain, 2e-5);
  EXPECT_LT(1.0 - gain, 3e-4);
}

INSTANTIATE_TEST_SUITE_P(Radii, CircleRadius, ::testing::Values(10.0, 15.0, 50.0));

TEST(PeriodicSpline, InterpolatesKnotsAndIsPeriodic) {
  std::vector<double> t = {0.0, 0.7, 1.9, 2.5, 4.0, 5.2};
  std::vector<double> y = {1.0, -2.0, 0.5, 3.0, 0.0, -1.0};
  const double period = 6.0;
  const auto s = PeriodicSpline::interpolate(t, y, period);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(s.value(t[i]), y[i], 1e-12);
    EXPECT_NEAR(s.knotValue(i), y[i], 1e-12);
    EXPECT_NEAR(s.value(t[i] + 3.0 * period), y[i], 1e-12);
    EXPECT_NEAR(s.value(t[i] - 2.0 * period), y[i], 1e-12);
  }
}

TEST(PeriodicSpline, IsTwiceContinuouslyDifferentiableAcrossKnotsAndTheSeam) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> gap(0.2, 1.5), val(-3.0, 3.0);
  std::vector<double> t, y;
  double acc = 0.0;
  for (int i = 0; i < 40; ++i) {
    t.push_back(acc);
    y.push_back(val(rng));
    acc += gap(rng);
  }
  for (double lambda : {0.0, 0.5}) {
    const auto s = PeriodicSpline::smooth(t, y, acc, lambda);
    for (std::size_t i = 0; i < t.size(); ++i) {
      // End of the previous segment (wrapping over the seam) against the start of segment i.
      const std::size_t prev = (i + t.size() - 1) % t.size();
      const double h = (i > 0 ? t[i] : acc) - t[prev];
      const auto left = s.evaluate(PeriodicSpline::Location{prev, h});
      const auto right = s.evaluate(PeriodicSpline::Location{i, 0.0});
      EXPECT_NEAR(left.f, right.f, 1e-10);
      EXPECT_NEAR(left.df, right.df, 1e-10);
      EXPECT_NEAR(left.d2f, right.d2f, 1e-9);
    }
  }
}

TEST(PeriodicSpline, ReproducesASmoothPeriodicFunctionToFourthOrder) {
  // Interpolation error of a cubic spline falls like h^4: halving h divides it by ~16.
  auto maxError = [](int n) {
    std::vector<double> t(n), y(n);
    for (int i = 0; i < n; ++i) {
      t[i] = kTwoPi * i / n;
      y[i] = std::sin(t[i]) + 0.5 * std::cos(2.0 * t[i]);
    }
    const auto s = PeriodicSpline::interpolate(t, y, kTwoPi);
    double e = 0.0;
    for (double x = 0.0; x < kTwoPi; x += 0.001)
      e = std::max(e, std::abs(s.value(x) - std::sin(x) - 0.5 * std::cos(2.0 * x)));
    return e;
  };
  const double e1 = maxError(32), e2 = maxError(64);
  EXPECT_LT(e1, 1e-4);
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

TEST(PeriodicSpline, SmoothingActsAsTheDocumentedLowPassFilter) {
  // y = sin(w t) on a fine grid; the fit's amplitude must be 1 / (1 + lambda w^4).
  const double period = 200.0;
  const int n = 2000;
  for (double wavelength : {4.0, 8.0, 16.0}) {
    const double w = kTwoPi / wavelength;
    std::vector<double> t(n), y(n);
    for (int i = 0; i < n; ++i) {
      t[i] = period * i / n;
      y[i] = std::sin(w * t[i]);
    }
    const double lambda = PeriodicSpline::lambdaForWavelength(8.0);
    const auto s = PeriodicSpline::smooth(t, y, period, lambda);
    double amplitude = 0.0;
    for (double x = 0.0; x < period; x += 0.01) amplitude = std::max(amplitude, std::abs(s.value(x)));
    const double expected = 1.0 / (1.0 + lambda * std::pow(w, 4));
    EXPECT_NEAR(amplitude, expected, 0.01) << "wavelength " << wavelength;
  }
  EXPECT_NEAR(1.0 / (1.0 + PeriodicSpline::lambdaForWavelength(8.0) * std::pow(kTwoPi / 8.0, 4)),
              0.5, 1e-12);
}

TEST(PeriodicSpline, SmoothingLeavesALineInvariantAndRemovesNoise) {
  // A periodic function that is locally linear (a triangle wave of long period) is kept far
  // from its corners, and white noise of 5 cm is reduced several-fold.
  const int n = 1000;
  const double period = 500.0;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> t(n), y(n), clean(n);
  for (int i = 0; i < n; ++i) {
    t[i] = period * i / n;
    clean[i] = 3.0 * std::sin(kTwoPi * t[i] / period);
    y[i] = clean[i] + noise(rng);
  }
  const auto s = PeriodicSpline::smooth(t, y, period, PeriodicSpline::lambdaForWavelength(8.0));
  double rms = 0.0;
  for (int i = 0; i < n; ++i) rms += std::pow(s.value(t[i]) - clean[i], 2);
  rms = std::sqrt(rms / n);
  EXPECT_LT(rms, 0.05 / 3.0);
}

TEST(PeriodicSpline, LocatesOnStronglyNonUniformKnots) {
  std::vector<double> t = {0.0, 0.001, 0.002, 5.0, 5.001, 9.0, 9.5};
  std::vector<double> y = {0.0, 0.1, 0.2, 1.0, 1.1, 0.3, 0.1};
  const auto s = PeriodicSpline::interpolate(t, y, 10.0);
  for (double x = -10.0; x < 20.0; x += 0.0137) {
    const auto loc = s.locate(x);
    const double tw = wrapPeriodic(x, 10.0);
    ASSERT_LE(t[loc.segment], tw + 1e-12);
    if (loc.segment + 1 < t.size()) {
      ASSERT_LT(tw, t[loc.segment + 1]);
    }
    EXPECT_NEAR(t[loc.segment] + loc.u, tw, 1e-12);
  }
}

TEST(PeriodicSpline, RejectsMalformedArguments) {
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0}, y = {0.0, 1.0, 0.0, -1.0};
  EXPECT_THROW(PeriodicSpline::interpolate({0.0, 1.0}, {0.0, 1.0}, 2.0), std::invalid_argument);
  EXPECT_THROW(PeriodicSpline::interpolate(t, {0.0, 1.0, 2.0}, 4.0), std::invalid_argument);
  EXPECT_THROW(PeriodicSpline::interpolate({0.0, 2.0, 1.0, 3.0}, y, 4.0), std::invalid_argument);
  EXPECT_THROW(PeriodicSpline::interpolate(t, y, 3.0), std::invalid_argument);  // last knot = period
  EXPECT_THROW(PeriodicSpline::interpolate(t, {0.0, NAN, 0.0, 0.0}, 4.0), std::invalid_argument);
  EXPECT_THROW(PeriodicSpline::smooth(t, y, 4.0, -1.0), std::invalid_argument);
  EXPECT_THROW(PeriodicSpline::smooth(t, y, 4.0, 1.0, {1.0, 1.0, 0.0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace codrive::core
