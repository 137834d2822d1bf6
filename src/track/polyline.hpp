#pragma once
// Geometry of closed polylines (boundaries through cone centres, sampled centre lines).
// A loop of n points has n segments; segment i joins point i to point (i + 1) % n.
#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace codrive::track {

using Loop = std::vector<Eigen::Vector2d>;

/// Signed area (> 0 counter-clockwise).
double signedArea(const Loop& loop);

/// Length of the closed loop.
double perimeter(const Loop& loop);

/// True when the closed segments [a, b] and [c, d] share a point.
bool segmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c, const Eigen::Vector2d& d);

/// First pair (i, j), i < j, of non-adjacent intersecting segments of the loop, if any.
/// Uses a uniform grid, so long loops stay fast.
std::optional<std::pair<std::size_t, std::size_t>> findSelfIntersection(const Loop& loop);

/// First pair (i, j) of a segment i of loop a and a segment j of loop b that intersect, if any
/// (same grid as findSelfIntersection).
std::optional<std::pair<std::size_t, std::size_t>> findCrossing(const Loop& a, const Loop& b);

/// Closest point of the closed loop to p.
struct PolylinePoint {
  Eigen::Vector2d point;
  double distance = 0.0;
  std::size_t segment = 0;
};
PolylinePoint closestPoint(const Loop& loop, const Eigen::Vector2d& p);

/// Distance from p to the segment a-b [m].
double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// Smallest t > 0 with origin + t * dir on the loop, if the ray hits it.
std::optional<double> rayHit(const Loop& loop, const Eigen::Vector2d& origin,
                             const Eigen::Vector2d& dir);

}  // namespace codrive::track
