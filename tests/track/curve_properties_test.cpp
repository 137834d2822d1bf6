// Property tests of the arc-length spline and the Frenet projection on random smooth closed
// curves (fourier_curve.hpp, seeded): the path built from samples of a known curve must have
// its length, heading and curvature, be parameterised by arc length, be continuous across the
// seam, and project every point to its nearest foot point.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/angles.hpp"
#include "fourier_curve.hpp"
#include "track/planar_spline.hpp"
#include "track/reference_path.hpp"

namespace codrive::track {
namespace {

using core::kTwoPi;
using testing::FourierCurve;

constexpr unsigned kCurves = 12;        // seeds 1 .. kCurves
constexpr double kSampleSpacing_m = 0.5;
constexpr double kWidth_m = 2.0;

/// The curve as a track: samples every ~0.5 m, interpolated (no smoothing), constant widths.
ReferencePath pathOf(const FourierCurve& c) {
  const int n = static_cast<int>(std::round(c.length() / kSampleSpacing_m));
  TrackOptions options;
  options.smoothing = 0.0;
  return makeReferencePath(c.samples(n), std::vector<double>(n, kWidth_m), std::vector<double>(n, kWidth_m),
                           "fourier", options);
}

/// Arc length from theta = 0 along the curve: a table at 2048 steps of theta (Simpson on each),
/// then Simpson from the nearest node below; far below the tolerances asked.
class ArcLength {
 public:
  explicit ArcLength(const FourierCurve& c) : c_(c), s_(kNodes + 1, 0.0) {
    for (int k = 0; k < kNodes; ++k) s_[k + 1] = s_[k] + simpson(step() * k, step() * (k + 1));
  }
  double to(double theta) const {
    const double turns = std::floor(theta / kTwoPi), local = theta - turns * kTwoPi;
    const int k = std::min(kNodes - 1, static_cast<int>(local / step()));
    return turns * s_[kNodes] + s_[k] + simpson(step() * k, local);
  }

 private:
  static constexpr int kNodes = 2048;
  static double step() { return kTwoPi / kNodes; }
  double simpson(double a, double b) const {
    const int m = 8;
    const double h = (b - a) / m;
    double sum = c_.speed(a) + c_.speed(b);
    for (int i = 1; i < m; ++i) sum += (i % 2 ? 4.0 : 2.0) * c_.speed(a + i * h);
    return sum * h / 3.0;
  }
  const FourierCurve& c_;
  std::vector<double> s_;
};

/// Distance from p to the path by brute force: every 10 cm, then golden-section refinement
/// around the best sample.
double bruteForceDistance(const ReferencePath& path, const Eigen::Vector2d& p) {
  const int m = static_cast<int>(path.length() / 0.1);
  double best_s = 0.0, best = INFINITY;
  for (int i = 0; i < m; ++i) {
    const double s = path.length() * i / m, d = (path.position(s) - p).norm();
    if (d < best) {
      best = d;
      best_s = s;
    }
  }
  double lo = best_s - 0.1, hi = best_s + 0.1;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 60; ++it) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if ((path.position(a) - p).norm() < (path.position(b) - p).norm()) hi = b;
    else lo = a;
  }
  return std::min(best, (path.position(0.5 * (lo + hi)) - p).norm());
}

class FourierCurves : public ::testing::TestWithParam<unsigned> {
 protected:
  FourierCurves() : curve_(FourierCurve::random(GetParam())), path_(pathOf(curve_)), arc_(curve_) {}
  FourierCurve curve_;
  ReferencePath path_;
  ArcLength arc_;
};

TEST_P(FourierCurves, LengthIsTheCurvesArcLength) {
  EXPECT_NEAR(path_.length(), curve_.length(), 1e-6 * curve_.length());
}

TEST_P(FourierCurves, ParameterIsArcLengthAndMatchesTheCurvesOwn) {
  // Unit speed in s, and the foot point of the curve's point at theta sits at its arc length.
  std::mt19937 rng(GetParam());
  std::uniform_real_distribution<double> us(0.0, path_.length()), utheta(0.0, kTwoPi);
  for (int i = 0; i < 200; ++i) {
    const double s = us(rng), h = 1e-4;
    const double speed = (path_.position(s + h) - path_.position(s - h)).norm() / (2.0 * h);
    ASSERT_NEAR(speed, 1.0, 1e-5) << "s = " << s;  // 1e-7 per knot gap on average, not pointwise
    const double theta = utheta(rng);
    const Eigen::Vector2d p = curve_.point(theta);
    const FrenetPose pose = path_.project(p.x(), p.y());
    ASSERT_NEAR(path_.deltaS(arc_.to(theta), pose.s_m), 0.0, 1e-5) << "theta = " << theta;
    ASSERT_NEAR(pose.n_m, 0.0, 1e-5) << "theta = " << theta;  // the interpolation error, ~1 um
  }
}

TEST_P(FourierCurves, HeadingAndCurvatureAreTheCurves) {
  double worst_kappa = 0.0, worst_dkappa = 0.0, worst_heading = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double theta = kTwoPi * (i + 0.37) / 2000;
    const double s = path_.wrap(arc_.to(theta));
    worst_heading = std::max(worst_heading, std::abs(core::wrapAngle(path_.heading(s) - curve_.heading(theta))));
    worst_kappa = std::max(worst_kappa, std::abs(path_.curvature(s) - curve_.curvature(theta)));
    worst_dkappa = std::max(worst_dkappa, std::abs(path_.curvatureDerivative(s) - curve_.curvatureDerivative(theta)));
  }
  // Two interpolations at 0.5 m (the samples, then the arc-length resampling): on the 12 seeds
  // at most 7e-6 rad, 1.4e-4 1/m (bends down to 6 m radius) and 1.7e-3 1/m^2.
  EXPECT_LT(worst_heading, 2e-5);
  EXPECT_LT(worst_kappa, 5e-4);
  EXPECT_LT(worst_dkappa, 5e-3);
}

TEST_P(FourierCurves, ContinuousAcrossTheSeam) {
  // Value, tangent and curvature at the end of the lap meet those at its start.
  const double l = path_.length(), eps = 1e-7;
  EXPECT_LT((path_.position(l - eps) - path_.position(eps)).norm(), 3.0 * eps);
  EXPECT_LT((path_.position(l) - path_.position(0.0)).norm(), 1e-9);
  EXPECT_NEAR(core::wrapAngle(path_.heading(l - eps) - path_.heading(eps)), 0.0, 1e-6);
  EXPECT_NEAR(path_.curvature(l - eps), path_.curvature(eps), 1e-6);
  EXPECT_NEAR(path_.widthLeft(l - eps), path_.widthLeft(eps), 1e-6);
  EXPECT_NEAR(path_.widthRight(l - eps), path_.widthRight(eps), 1e-6);
  // The tangent by a central difference across the seam is the heading there.
  const Eigen::Vector2d d = (path_.position(1e-4) - path_.position(-1e-4)) / 2e-4;
  EXPECT_NEAR(d.norm(), 1.0, 1e-6);
  EXPECT_NEAR(core::wrapAngle(std::atan2(d.y(), d.x()) - path_.heading(0.0)), 0.0, 1e-6);
}

TEST_P(FourierCurves, ProjectionOfThePointAtSNReturnsSN) {
  // |n| up to 90 % of the local radius of curvature on the inner side (where the normals
  // cross) and of the mean radius outside; a point whose nearest foot is elsewhere on the lap
  // (a neighbouring bend) is outside the property and skipped.
  std::mt19937 rng(100 + GetParam());
  std::uniform_real_distribution<double> us(0.0, path_.length()), uf(-0.9, 0.9), guess(-1.0, 1.0);
  int tested = 0;
  for (int i = 0; i < 400; ++i) {
    const double s = us(rng), kappa = path_.curvature(s), f = uf(rng);
    const bool inner = (f > 0.0) == (kappa > 0.0);
    const double n = f * (inner ? std::min(1.0 / std::abs(kappa), curve_.meanRadius()) : curve_.meanRadius());
    const Eigen::Vector2d p = path_.toCartesian(s, n);
    if (bruteForceDistance(path_, p) < std::abs(n) - 1e-6) continue;
    ++tested;
    const FrenetPose global = path_.project(p.x(), p.y());
    ASSERT_NEAR(path_.deltaS(s, global.s_m), 0.0, 1e-6) << "s = " << s << " n = " << n;
    ASSERT_NEAR(global.n_m, n, 1e-6) << "s = " << s;
    const FrenetPose local = path_.project(p.x(), p.y(), 0.0, s + guess(rng));
    ASSERT_NEAR(path_.deltaS(s, local.s_m), 0.0, 1e-6) << "s = " << s << " n = " << n;
    ASSERT_NEAR(local.n_m, n, 1e-6) << "s = " << s;
  }
  EXPECT_GT(tested, 300);
}

TEST_P(FourierCurves, GlobalProjectionFindsTheNearestPoint) {
  // Any point near the track (up to two mean radii from the centre line's box): the foot
  // point is the nearest of the whole lap and the pose maps back to the point.
  Eigen::Vector2d lo = path_.position(0.0), hi = lo;
  for (double s = 0.0; s < path_.length(); s += 1.0) {
    lo = lo.cwiseMin(path_.position(s));
    hi = hi.cwiseMax(path_.position(s));
  }
  const double pad = curve_.meanRadius();
  std::mt19937 rng(200 + GetParam());
  std::uniform_real_distribution<double> ux(lo.x() - pad, hi.x() + pad), uy(lo.y() - pad, hi.y() + pad);
  for (int i = 0; i < 150; ++i) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    const FrenetPose pose = path_.project(p.x(), p.y(), 0.3);
    ASSERT_LE(std::abs(pose.n_m), bruteForceDistance(path_, p) + 1e-6) << "p = " << p.transpose();
    ASSERT_LT((path_.toCartesian(pose.s_m, pose.n_m) - p).norm(), 1e-6) << "p = " << p.transpose();
    ASSERT_NEAR(pose.mu_rad, core::wrapAngle(0.3 - path_.heading(pose.s_m)), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, FourierCurves, ::testing::Range(1u, kCurves + 1));

TEST(FourierPlanarSpline, ArcLengthHelpersInvertEachOther) {
  // The builder's chord-length spline through the curve's samples: arc length at a parameter
  // and the parameter at an arc length are inverse, and a point on the curve is its own closest.
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const FourierCurve c = FourierCurve::random(seed);
    const auto pts = c.samples(static_cast<int>(c.length() / 1.5));
    std::vector<double> t(pts.size()), x(pts.size()), y(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      t[i] = i == 0 ? 0.0 : t[i - 1] + (pts[i] - pts[i - 1]).norm();
      x[i] = pts[i].x();
      y[i] = pts[i].y();
    }
    const double period = t.back() + (pts.front() - pts.back()).norm();
    const PlanarSpline spline{core::PeriodicSpline::interpolate(t, x, period),
                              core::PeriodicSpline::interpolate(t, y, period)};
    const auto cum = spline.cumulativeLengths();
    EXPECT_NEAR(cum.back(), c.length(), 1e-4 * c.length()) << "seed " << seed;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> usigma(0.0, cum.back());
    for (int i = 0; i < 300; ++i) {
      const double sigma = usigma(rng);
      const double param = spline.parameterAtArcLength(sigma, cum);
      ASSERT_NEAR(spline.arcLengthAt(param, cum), sigma, 1e-9 * cum.back()) << "seed " << seed;
      ASSERT_NEAR(core::wrapAngle(kTwoPi * (spline.closestParameter(spline.position(param)) - param) / period), 0.0,
                  1e-9)
          << "seed " << seed << " sigma " << sigma;
    }
  }
}

}  // namespace
}  // namespace codrive::track
