// Ordering a side's cones into a loop.
#include "track/cone_ordering.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/error.hpp"

namespace codrive::track {
namespace {

constexpr double kOutlierLinkFactor = 50.0;    // link / median link marking an outlier cone ...
constexpr double kOutlierLinkFloor_m = 100.0;  // ... when also longer than this

constexpr double kLongLink = 3.0;  // a link this many median links long is out of the ordinary


std::vector<double> linksOf(const std::vector<Cone>& loop) {
  std::vector<double> links(loop.size());
  for (std::size_t i = 0; i < loop.size(); ++i) links[i] = (loop[(i + 1) % loop.size()].position - loop[i].position).norm();
  return links;
}

/// Moves the cones out of place from rest to strays: far from both list neighbours and a detour
/// between them (a cone between two gaps lies on the way), one cone or up to three listed
/// together (colour errors of one place). Two strays near each other may hide each other (the
/// second on the way from the first back to the loop): the test is repeated on what is left.
void takeStrays(std::vector<Cone>& rest, std::vector<Cone>& strays, std::size_t few, double median_link,
                double long_link) {
  for (bool found = true; found && strays.size() <= few && rest.size() >= 3;) {
    found = false;
    const std::size_t m = rest.size();
    const std::vector<double> links = linksOf(rest);
    std::vector<bool> stray(m, false);
    for (std::size_t run = 1; run <= 3 && m > run + 3; ++run)
      for (std::size_t i = 0; i < m; ++i) {
        const std::size_t last = (i + run - 1) % m;
        if (!(links[(i + m - 1) % m] > long_link && links[last] > long_link)) continue;
        double detour = links[(i + m - 1) % m] -
                        (rest[(last + 1) % m].position - rest[(i + m - 1) % m].position).norm();
        for (std::size_t k = 0; k < run; ++k) detour += links[(i + k) % m];
        if (detour > 2.0 * median_link)
          for (std::size_t k = 0; k < run; ++k) stray[(i + k) % m] = true;
      }
    std::vector<Cone> kept;
    for (std::size_t i = 0; i < m; ++i) {
      (stray[i] ? strays : kept).push_back(rest[i]);
      found = found || stray[i];
    }
    rest = std::move(kept);
  }
}

/// A stray near one of its list's neighbours (a colour error appended next to a gap) makes the
/// loop cross itself: of the cones ending the two crossing links, the one whose removal shortens
/// the loop most is out of place, if it is off the way and far from a list neighbour.
void takeCrossingStrays(std::vector<Cone>& rest, std::vector<Cone>& strays, std::size_t few, double median_link,
                        double long_link) {
  while (strays.size() <= few && rest.size() > 3) {
    const auto hit = findSelfIntersection(positions(rest));
    if (!hit) return;
    const std::size_t m = rest.size();
    auto detour = [&](std::size_t i) {
      const Eigen::Vector2d& prev = rest[(i + m - 1) % m].position;
      const Eigen::Vector2d& next = rest[(i + 1) % m].position;
      return (rest[i].position - prev).norm() + (next - rest[i].position).norm() - (next - prev).norm();
    };
    std::size_t worst = hit->first;
    for (std::size_t i : {hit->first, (hit->first + 1) % m, hit->second, (hit->second + 1) % m})
      if (detour(i) > detour(worst)) worst = i;
    const double far_m = std::max((rest[worst].position - rest[(worst + m - 1) % m].position).norm(),
                                  (rest[(worst + 1) % m].position - rest[worst].position).norm());
    if (!(detour(worst) > 2.0 * median_link && far_m > long_link)) return;  // no stray: the order is no loop
    strays.push_back(rest[worst]);
    rest.erase(rest.begin() + static_cast<long>(worst));
  }
}

/// The file order, when it is one: a mapping run lists most cones in driving order, may miss a
/// few (long links) and add a few out of place (cones far from both their list neighbours).
/// Those are put where they lengthen the loop least; nullopt when the order is no loop.
std::optional<std::vector<Cone>> fileOrder(const std::vector<Cone>& cones) {
  const std::size_t n = cones.size();
  const std::size_t few = std::max<std::size_t>(3, n / 10);
  const double median_link = median(linksOf(cones));
  const double long_link = kLongLink * median_link;
  std::vector<Cone> rest = cones, strays;
  takeStrays(rest, strays, few, median_link, long_link);
  takeCrossingStrays(rest, strays, few, median_link, long_link);
  if (strays.size() > few || rest.size() < 3) return std::nullopt;
  const std::vector<double> rest_links = linksOf(rest);
  if (static_cast<std::size_t>(std::count_if(rest_links.begin(), rest_links.end(),
                                             [&](double l) { return l > long_link; })) > few)
    return std::nullopt;
  if (findSelfIntersection(positions(rest))) return std::nullopt;
  for (const Cone& c : strays) {
    std::size_t best = 0;
    double best_cost = INFINITY;
    for (std::size_t j = 0; j < rest.size(); ++j) {
      const Eigen::Vector2d& a = rest[j].position;
      const Eigen::Vector2d& b = rest[(j + 1) % rest.size()].position;
      const double cost = (a - c.position).norm() + (c.position - b).norm() - (a - b).norm();
      if (cost < best_cost) {
        best_cost = cost;
        best = j;
      }
    }
    rest.insert(rest.begin() + static_cast<long>(best) + 1, c);
  }
  if (findSelfIntersection(positions(rest))) return std::nullopt;
  return rest;
}

/// A cone far from both neighbours in the ordered loop is an outlier, not a boundary.
void checkNoOutlier(const std::vector<Cone>& loop, const std::string& file, const std::string& side) {
  const std::size_t n = loop.size();
  const std::vector<double> links = linksOf(loop);
  const double median_link = median(links);
  const double limit = std::max(kOutlierLinkFactor * median_link, kOutlierLinkFloor_m);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    if (links[i] > limit && links[prev] > limit) {
      std::ostringstream msg;
      msg << describe(side, loop[i]) << " is " << std::min(links[i], links[prev])
          << " m from its neighbours, cones are " << median_link << " m apart (an outlier?)";
      throw InputError(file, loop[i].line, msg.str());
    }
  }
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
  return values[values.size() / 2];
}

double medianLink(const std::vector<Cone>& loop) { return median(linksOf(loop)); }

std::string describe(const std::string& side, const Cone& cone) {
  std::ostringstream s;
  s << side << " cone at (" << cone.position.x() << ", " << cone.position.y() << ")";
  return s.str();
}

Loop positions(const std::vector<Cone>& cones) {
  Loop loop;
  for (const auto& c : cones) loop.push_back(c.position);
  return loop;
}

std::vector<Cone> orderedLoop(const std::vector<Cone>& cones, const std::string& file,
                              const std::string& side) {
  if (auto loop = fileOrder(cones)) {
    checkNoOutlier(*loop, file, side);
    return *loop;
  }
  const std::size_t n = cones.size();
  // Nearest-neighbour chain from the first cone ...
  std::vector<std::size_t> order{0};
  std::vector<bool> used(n, false);
  used[0] = true;
  for (std::size_t k = 1; k < n; ++k) {
    const Eigen::Vector2d& last = cones[order.back()].position;
    std::size_t best = n;
    double best_d = INFINITY;
    for (std::size_t j = 0; j < n; ++j) {
      if (used[j]) continue;
      const double d = (cones[j].position - last).norm();
      if (d < best_d) {
        best_d = d;
        best = j;
      }
    }
    used[best] = true;
    order.push_back(best);
  }
  // ... then 2-opt: undo crossings and detours the greedy chain made.
  auto p = [&](std::size_t k) -> const Eigen::Vector2d& { return cones[order[k % n]].position; };
  for (int pass = 0; pass < 200; ++pass) {
    bool improved = false;
    for (std::size_t i = 0; i + 2 < n; ++i) {
      for (std::size_t j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;
        const double before = (p(i) - p(i + 1)).norm() + (p(j) - p(j + 1)).norm();
        const double after = (p(i) - p(j)).norm() + (p(i + 1) - p(j + 1)).norm();
        if (after < before - 1e-9) {
          std::reverse(order.begin() + static_cast<long>(i) + 1,
                       order.begin() + static_cast<long>(j) + 1);
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
  std::vector<Cone> result;
  for (std::size_t k : order) result.push_back(cones[k]);
  checkNoOutlier(result, file, side);
  if (const auto hit = findSelfIntersection(positions(result)))
    throw InputError(file, result[hit->first].line,
                     "cannot order the " + side + " cones into a simple loop: the boundary "
                     "near " + describe(side, result[hit->first]) + " crosses itself");
  return result;
}

}  // namespace codrive::track
