#pragma once
// A closed planar curve made of two periodic splines x(t), y(t) on the same knots, with the arc
// length helpers the path builder needs (the final path's parameter IS arc length; intermediate
// fits are not).
#include <Eigen/Core>

#include <cstddef>
#include <vector>

#include "core/periodic_spline.hpp"

namespace codrive::track {

struct PlanarSpline {
  core::PeriodicSpline x, y;

  double period() const { return x.period(); }
  std::size_t size() const { return x.size(); }
  Eigen::Vector2d position(double t) const;
  Eigen::Vector2d derivative(double t) const;
  /// Arc length of segment i (knot i to knot i + 1), Gauss-Legendre.
  double segmentLength(std::size_t i) const;
  /// Arc length from knot i to parameter knot_i + u within segment i.
  double partialLength(std::size_t i, double u) const;
  /// Cumulative arc length at each knot, size() + 1 entries (the last is the loop length).
  std::vector<double> cumulativeLengths() const;
  /// Arc length from knot 0 to parameter t.
  double arcLengthAt(double t, const std::vector<double>& cumulative) const;
  /// Parameter at arc length sigma in [0, loop length].
  double parameterAtArcLength(double sigma, const std::vector<double>& cumulative) const;
  /// Parameter of the point nearest p (knot search, then damped Newton).
  double closestParameter(const Eigen::Vector2d& p) const;
};

}  // namespace codrive::track
