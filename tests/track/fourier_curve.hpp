#pragma once
// Random smooth closed curves for property tests: a star-shaped polar curve
// r(theta) = r0 (1 + sum_k a_k cos(k theta) + b_k sin(k theta)), k = 2 .. 7, placed at a random
// centre and rotation and run either way round. Everything the track layer computes numerically
// (arc length, heading, curvature) is known here in closed form.
#include <Eigen/Core>

#include <cmath>
#include <random>
#include <vector>

#include "core/angles.hpp"

namespace codrive::track::testing {

class FourierCurve {
 public:
  /// The curve drawn from `seed`; redrawn (same stream) until its tightest radius of curvature
  /// is at least min_radius_m, so tracks of moderate width fit on it.
  static FourierCurve random(unsigned seed, double min_radius_m = 6.0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> radius(20.0, 50.0), unit(-1.0, 1.0), angle(0.0, core::kTwoPi),
        offset(-200.0, 200.0);
    while (true) {
      FourierCurve c;
      c.r0_ = radius(rng);
      for (int k = 2; k <= kHarmonics + 1; ++k) {
        c.a_.push_back(0.3 * unit(rng) / (k * k));
        c.b_.push_back(0.3 * unit(rng) / (k * k));
      }
      c.direction_ = unit(rng) < 0.0 ? -1.0 : 1.0;
      c.rotation_ = angle(rng);
      c.centre_ = {offset(rng), offset(rng)};
      if (c.minRadiusOfCurvature() >= min_radius_m) return c;
    }
  }

  /// Point at curve parameter theta (one lap per 2 pi, any real theta).
  Eigen::Vector2d point(double theta) const {
    const double r = polar(theta, 0), phi = direction_ * theta + rotation_;
    return centre_ + r * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  }
  /// d point / d theta.
  Eigen::Vector2d tangent(double theta) const {
    const double r = polar(theta, 0), dr = polar(theta, 1), phi = direction_ * theta + rotation_;
    return dr * Eigen::Vector2d(std::cos(phi), std::sin(phi)) +
           direction_ * r * Eigen::Vector2d(-std::sin(phi), std::cos(phi));
  }
  double speed(double theta) const { return tangent(theta).norm(); }
  /// Heading of the tangent [rad].
  double heading(double theta) const {
    const Eigen::Vector2d t = tangent(theta);
    return std::atan2(t.y(), t.x());
  }
  /// Signed curvature [1/m], > 0 turning left in the driving direction (increasing theta).
  double curvature(double theta) const {
    const double r = polar(theta, 0), dr = polar(theta, 1), d2r = polar(theta, 2);
    return direction_ * (r * r + 2.0 * dr * dr - r * d2r) / std::pow(r * r + dr * dr, 1.5);
  }
  /// d kappa / d s [1/m^2], from the closed-form d kappa / d theta over the speed.
  double curvatureDerivative(double theta) const {
    const double r = polar(theta, 0), dr = polar(theta, 1), d2r = polar(theta, 2), d3r = polar(theta, 3);
    const double num = r * r + 2.0 * dr * dr - r * d2r, den = r * r + dr * dr;
    const double dnum = 2.0 * r * dr + 4.0 * dr * d2r - dr * d2r - r * d3r, dden = 2.0 * r * dr + 2.0 * dr * d2r;
    const double dkappa = direction_ * (dnum * std::pow(den, -1.5) - 1.5 * num * std::pow(den, -2.5) * dden);
    return dkappa / std::sqrt(den);
  }
  /// Lap length: the trapezoidal rule, spectrally accurate on a smooth periodic integrand.
  double length() const {
    const int m = 8192;
    double sum = 0.0;
    for (int i = 0; i < m; ++i) sum += speed(core::kTwoPi * i / m);
    return sum * core::kTwoPi / m;
  }
  double minRadiusOfCurvature() const {
    double kappa = 0.0;
    for (int i = 0; i < 4096; ++i) kappa = std::max(kappa, std::abs(curvature(core::kTwoPi * i / 4096)));
    return 1.0 / kappa;
  }
  /// n samples at equal steps of theta, starting at theta = 0.
  std::vector<Eigen::Vector2d> samples(int n) const {
    std::vector<Eigen::Vector2d> p;
    for (int i = 0; i < n; ++i) p.push_back(point(core::kTwoPi * i / n));
    return p;
  }
  double meanRadius() const { return r0_; }

 private:
  static constexpr int kHarmonics = 6;
  /// d^order r / d theta^order.
  double polar(double theta, int order) const {
    double sum = order == 0 ? 1.0 : 0.0;
    for (int j = 0; j < kHarmonics; ++j) {
      const double k = j + 2.0, c = std::cos(k * theta), s = std::sin(k * theta);
      const double kp = std::pow(k, order);
      switch (order % 4) {
        case 0: sum += kp * (a_[j] * c + b_[j] * s); break;
        case 1: sum += kp * (-a_[j] * s + b_[j] * c); break;
        case 2: sum += kp * (-a_[j] * c - b_[j] * s); break;
        default: sum += kp * (a_[j] * s - b_[j] * c); break;
      }
    }
    return r0_ * sum;
  }

  double r0_ = 30.0;
  std::vector<double> a_, b_;
  double direction_ = 1.0;  // +1 counter-clockwise in theta, -1 clockwise
  double rotation_ = 0.0;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
};

}  // namespace codrive::track::testing
