#include "track/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace codrive::track {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double v = cross(b - a, c - a);
  const double scale = (b - a).norm() * (c - a).norm();
  if (std::abs(v) <= 1e-12 * scale) return 0;
  return v > 0.0 ? 1 : -1;
}

Eigen::Vector2d nearestOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

bool onSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return p.x() <= std::max(a.x(), b.x()) && p.x() >= std::min(a.x(), b.x()) &&
         p.y() <= std::max(a.y(), b.y()) && p.y() >= std::min(a.y(), b.y());
}

}  // namespace

double signedArea(const Loop& loop) {
  double twice = 0.0;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) twice += cross(loop[i], loop[(i + 1) % n]);
  return 0.5 * twice;
}

double perimeter(const Loop& loop) {
  double length = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) length += (loop[(i + 1) % loop.size()] - loop[i]).norm();
  return length;
}

bool segmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && onSegment(a, b, c)) return true;
  if (o2 == 0 && onSegment(a, b, d)) return true;
  if (o3 == 0 && onSegment(c, d, a)) return true;
  if (o4 == 0 && onSegment(c, d, b)) return true;
  return false;
}

std::optional<std::pair<std::size_t, std::size_t>> findSelfIntersection(const Loop& loop) {
  const std::size_t n = loop.size();
  if (n < 4) return std::nullopt;
  double cell = 0.0;
  for (std::size_t i = 0; i < n; ++i) cell = std::max(cell, (loop[(i + 1) % n] - loop[i]).norm());
  if (!(cell > 0.0)) return std::nullopt;
  // Each segment is registered in every grid cell its bounding box touches (at most 4 as the
  // cell is as long as the longest segment); only segments sharing a cell are compared.
  std::unordered_map<long long, std::vector<std::size_t>> grid;
  auto key = [](long long gx, long long gy) { return gx * 73856093LL ^ gy * 19349663LL; };
  std::vector<std::pair<std::size_t, std::size_t>> hits;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = loop[i];
    const Eigen::Vector2d& b = loop[(i + 1) % n];
    const long long x0 = static_cast<long long>(std::floor(std::min(a.x(), b.x()) / cell));
    const long long x1 = static_cast<long long>(std::floor(std::max(a.x(), b.x()) / cell));
    const long long y0 = static_cast<long long>(std::floor(std::min(a.y(), b.y()) / cell));
    const long long y1 = static_cast<long long>(std::floor(std::max(a.y(), b.y()) / cell));
    for (long long gx = x0; gx <= x1; ++gx)
      for (long long gy = y0; gy <= y1; ++gy) grid[key(gx, gy)].push_back(i);
  }
  std::optional<std::pair<std::size_t, std::size_t>> best;
  for (const auto& entry : grid) {
    const auto& segs = entry.second;
    for (std::size_t u = 0; u < segs.size(); ++u) {
      for (std::size_t v = u + 1; v < segs.size(); ++v) {
        std::size_t i = segs[u], j = segs[v];
        if (i > j) std::swap(i, j);
        if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a point
        if (best && *best <= std::make_pair(i, j)) continue;
        if (segmentsIntersect(loop[i], loop[(i + 1) % n], loop[j], loop[(j + 1) % n]))
          best = std::make_pair(i, j);
      }
    }
  }
  return best;
}

std::optional<std::pair<std::size_t, std::size_t>> findCrossing(const Loop& a, const Loop& b) {
  if (a.size() < 2 || b.size() < 2) return std::nullopt;
  double cell = 0.0;
  for (const Loop* loop : {&a, &b})
    for (std::size_t i = 0; i < loop->size(); ++i)
      cell = std::max(cell, ((*loop)[(i + 1) % loop->size()] - (*loop)[i]).norm());
  if (!(cell > 0.0)) return std::nullopt;
  auto key = [](long long gx, long long gy) { return gx * 73856093LL ^ gy * 19349663LL; };
  auto cells = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q, auto&& visit) {
    const long long x0 = static_cast<long long>(std::floor(std::min(p.x(), q.x()) / cell));
    const long long x1 = static_cast<long long>(std::floor(std::max(p.x(), q.x()) / cell));
    const long long y0 = static_cast<long long>(std::floor(std::min(p.y(), q.y()) / cell));
    const long long y1 = static_cast<long long>(std::floor(std::max(p.y(), q.y()) / cell));
    for (long long gx = x0; gx <= x1; ++gx)
      for (long long gy = y0; gy <= y1; ++gy) visit(key(gx, gy));
  };
  std::unordered_map<long long, std::vector<std::size_t>> grid;
  for (std::size_t i = 0; i < a.size(); ++i)
    cells(a[i], a[(i + 1) % a.size()], [&](long long k) { grid[k].push_back(i); });
  std::optional<std::pair<std::size_t, std::size_t>> best;
  for (std::size_t j = 0; j < b.size(); ++j) {
    const Eigen::Vector2d& c = b[j];
    const Eigen::Vector2d& d = b[(j + 1) % b.size()];
    cells(c, d, [&](long long k) {
      const auto it = grid.find(k);
      if (it == grid.end()) return;
      for (std::size_t i : it->second)
        if ((!best || std::make_pair(i, j) < *best) && segmentsIntersect(a[i], a[(i + 1) % a.size()], c, d))
          best = std::make_pair(i, j);
    });
  }
  return best;
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (p - nearestOnSegment(p, a, b)).norm();
}

PolylinePoint closestPoint(const Loop& loop, const Eigen::Vector2d& p) {
  PolylinePoint best;
  best.distance = INFINITY;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d q = nearestOnSegment(p, loop[i], loop[(i + 1) % n]);
    const double d = (p - q).norm();
    if (d < best.distance) best = {q, d, i};
  }
  return best;
}

std::optional<double> rayHit(const Loop& loop, const Eigen::Vector2d& origin,
                             const Eigen::Vector2d& dir) {
  std::optional<double> best;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = loop[i];
    const Eigen::Vector2d e = loop[(i + 1) % n] - a;
    const double denom = cross(dir, e);
    if (std::abs(denom) < 1e-15) continue;  // parallel
    const Eigen::Vector2d ao = a - origin;
    const double t = cross(ao, e) / denom;    // along the ray
    const double u = cross(ao, dir) / denom;  // along the segment
    if (t > 0.0 && u >= 0.0 && u <= 1.0 && (!best || t < *best)) best = t;
  }
  return best;
}

}  // namespace codrive::track
