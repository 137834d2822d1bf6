#include "track/cone_centreline.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "track/cone_map_repair.hpp"
#include "track/planar_spline.hpp"
#include "track/polyline.hpp"
#include "track/start_heading.hpp"

namespace codrive::track {
namespace {

constexpr double kCentreSpacing_m = 1.0;    // spacing of the centre samples handed on
constexpr int kMaxCentreIterations = 8;
constexpr double kCentreTolerance_m = 1e-3;
constexpr double kMaxBoundarySamples = 20000.0;  // bounds the work on huge cone maps
constexpr double kMaxCentreGrowth = 1.5;  // centre length / longer boundary that means divergence

/// Points every ~spacing along the closed polyline.
Loop densify(const Loop& loop, double spacing) {
  Loop out;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = loop[i], b = loop[(i + 1) % n];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k < steps; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / steps));
  }
  return out;
}

PlanarSpline fitClosed(const Loop& pts, double lambda) {
  std::vector<double> t(pts.size()), x(pts.size()), y(pts.size());
  double acc = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) acc += (pts[i] - pts[i - 1]).norm();
    t[i] = acc;
    x[i] = pts[i].x();
    y[i] = pts[i].y();
  }
  const double period = acc + (pts.front() - pts.back()).norm();
  return {core::PeriodicSpline::smooth(t, x, period, lambda),
          core::PeriodicSpline::smooth(t, y, period, lambda)};
}

/// Drops points closer than min_gap to the previous kept one.
Loop thinned(const Loop& pts, double min_gap) {
  Loop out;
  for (const auto& p : pts)
    if (out.empty() || (p - out.back()).norm() >= min_gap) out.push_back(p);
  while (out.size() > 1 && (out.back() - out.front()).norm() < min_gap) out.pop_back();
  return out;
}

/// Where the lap starts: the big orange cones' midpoint, else where the file puts the car, else
/// between the first blue cone and its nearest yellow one.
Eigen::Vector2d startOf(const ConeMap& cones) {
  if (!cones.big_orange.empty()) {
    Eigen::Vector2d start = Eigen::Vector2d::Zero();
    for (const auto& c : cones.big_orange) start += c.position;
    return start / static_cast<double>(cones.big_orange.size());
  }
  if (cones.car_start) return cones.car_start->position;
  const Eigen::Vector2d first_left = cones.left.front().position;
  Eigen::Vector2d start = first_left;
  double best = INFINITY;
  for (const auto& c : cones.right) {
    const double d = (c.position - first_left).norm();
    if (d < best) {
      best = d;
      start = 0.5 * (first_left + c.position);
    }
  }
  return start;
}

/// The centre between the boundaries: from the midpoints between the left boundary and its
/// nearest right points, moved to the middle of each normal's chord until it settles.
Loop centreBetween(const Loop& boundary_left, const Loop& boundary_right, double lambda, const std::string& file) {
  Loop centre;
  for (const auto& p : densify(boundary_left, std::max(0.5, perimeter(boundary_left) / kMaxBoundarySamples)))
    centre.push_back(0.5 * (p + closestPoint(boundary_right, p).point));
  centre = thinned(centre, 0.25);
  if (centre.size() < 4) throw InputError(file, 0, "cone map too small for a centre line");
  // Between two boundaries the centre is about as long as they are. Where they cross, the
  // midpoints fold back and forth and the centre grows by half each iteration: stop there
  // rather than spend 30 times the work on a map that will be refused.
  const double max_centre_length = kMaxCentreGrowth * std::max(perimeter(boundary_left), perimeter(boundary_right));
  for (int it = 0; it < kMaxCentreIterations; ++it) {
    const PlanarSpline curve = fitClosed(centre, lambda);
    const auto cum = curve.cumulativeLengths();
    const double length = cum.back();
    if (!(length <= max_centre_length)) {
      std::ostringstream msg;
      msg << "the blue and yellow boundaries cross or swap sides: the centre line between them does not settle ("
          << length << " m long, the boundaries " << perimeter(boundary_left) << " and "
          << perimeter(boundary_right) << " m)";
      throw InputError(file, 0, msg.str());
    }
    const auto count = static_cast<std::size_t>(std::max(8.0, std::round(length / kCentreSpacing_m)));
    Loop next(count);
    double moved = 0.0;
    for (std::size_t j = 0; j < count; ++j) {
      const double t = curve.parameterAtArcLength(length * static_cast<double>(j) / count, cum);
      const Eigen::Vector2d c = curve.position(t);
      const Eigen::Vector2d tangent = curve.derivative(t).normalized();
      const Eigen::Vector2d normal(-tangent.y(), tangent.x());
      const auto to_left = rayHit(boundary_left, c, normal);
      const auto to_right = rayHit(boundary_right, c, -normal);
      const auto left_wrong = rayHit(boundary_right, c, normal);
      const auto right_wrong = rayHit(boundary_left, c, -normal);
      const bool clean = to_left && to_right && !(left_wrong && *left_wrong < *to_left) &&
                         !(right_wrong && *right_wrong < *to_right);
      if (clean) {
        next[j] = c + 0.5 * (*to_left - *to_right) * normal;
      } else {  // the normal misses a boundary (sharp cone corner): use the nearest points
        next[j] = 0.5 * (closestPoint(boundary_left, c).point + closestPoint(boundary_right, c).point);
      }
      moved = std::max(moved, (next[j] - c).norm());
    }
    centre = thinned(next, 0.25 * kCentreSpacing_m);
    if (centre.size() < 4) throw InputError(file, 0, "the blue and yellow boundaries leave no room for a centre line");
    if (moved < kCentreTolerance_m) break;
  }
  return centre;
}

/// Each centre sample between the boundaries: left edge on its left, right edge on its right.
void checkBetween(const RawTrack& raw, const Loop& boundary_left, const Loop& boundary_right) {
  const std::size_t n = raw.centre.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d tangent = raw.centre[(i + 1) % n] - raw.centre[(i + n - 1) % n];
    const Eigen::Vector2d normal(-tangent.y(), tangent.x());
    const Eigen::Vector2d to_l = closestPoint(boundary_left, raw.centre[i]).point - raw.centre[i];
    const Eigen::Vector2d to_r = closestPoint(boundary_right, raw.centre[i]).point - raw.centre[i];
    if (to_l.dot(normal) < -1e-6 || to_r.dot(normal) > 1e-6) {
      std::ostringstream msg;
      msg << "the blue and yellow boundaries cross or swap sides near (" << raw.centre[i].x() << ", "
          << raw.centre[i].y() << ")";
      throw InputError(raw.file, 0, msg.str());
    }
  }
}

}  // namespace

// A function-try-block: a spline refusing degenerate geometry becomes an InputError too.
RawTrack centreLineFromCones(const ConeMap& cones, const TrackOptions& options) try {
  const std::string& file = cones.file;
  const BoundaryLoops boundaries = repairConeMap(cones, options.map_repair);
  const Loop& boundary_left = boundaries.left;
  const Loop& boundary_right = boundaries.right;
  // Bounds the work below (a centre sample every metre) by what a real track needs.
  for (const Loop* boundary : {&boundary_left, &boundary_right})
    if (perimeter(*boundary) > kMaxLapLength_m) {
      std::ostringstream msg;
      msg << "the " << (boundary == &boundary_left ? "blue" : "yellow") << " boundary is "
          << perimeter(*boundary) << " m long, longer than any track (at most " << kMaxLapLength_m << " m)";
      throw InputError(file, 0, msg.str());
    }
  const Loop centre = centreBetween(boundary_left, boundary_right,
                                    core::PeriodicSpline::lambdaForWavelength(options.smoothing), file);

  RawTrack raw;
  raw.file = file;
  raw.name = fileStem(file);
  raw.start = startOf(cones);
  raw.map = boundaries.report;
  for (const auto& c : centre) {
    const PolylinePoint l = closestPoint(boundary_left, c), r = closestPoint(boundary_right, c);
    raw.centre.push_back(c);
    // the boundary is as uncertain as its cones scatter: the width keeps clear of that too
    raw.width_left_m.push_back(l.distance - boundaries.report.scatter_margin_left_m);
    raw.width_right_m.push_back(r.distance - boundaries.report.scatter_margin_right_m);
  }
  checkBetween(raw, boundary_left, boundary_right);
  checkStartHeading(cones, raw);
  return raw;
} catch (const std::invalid_argument& e) {
  throw InputError(cones.file, 0, std::string("degenerate cone map (") + e.what() + ")");
}

}  // namespace codrive::track
