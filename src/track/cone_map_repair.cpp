#include "track/cone_map_repair.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "track/cone_ordering.hpp"
#include "track/text_input.hpp"

namespace codrive::track {
namespace {

constexpr double kCoincident_m = 1e-3;      // cones closer than this are at one place
constexpr double kMisplacedMin_m = 2.5;     // off its neighbours' chord by this, a cone may stand on the other side (at
                                            // least 3 m away by the rules; a cone of its own side at a bend whose
                                            // neighbour is missing is less)
constexpr double kOnBoundaryShare = 0.5;    // ... and within this share of that of the other boundary ...
constexpr double kOnBoundaryMin_m = 0.5;    // ... or this distance, it bounds the other side (the
                                            // other side may miss cones there: its chord is off)
constexpr double kThinEvidenceLinks = 1.5;  // a link this many median links long bridges missing cones
constexpr double kBridgeSpacing_m = 1.0;    // spacing of the points bridging a link
constexpr double kBetterSeen = 0.5;         // the other side's gap at most this share of a gap's guides it
constexpr double kUnseenMargin = 0.03;      // width kept clear per metre from the nearest seen cone of a gap
constexpr double kMaxBridgePoints = 40000.0;  // bounds the work on huge maps
constexpr int kScatterSamplesMin = 8;

std::string where(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

std::string lineOf(const Cone& c) { return c.line > 0 ? " (line " + std::to_string(c.line) + ")" : ""; }


/// Centripetal Catmull-Rom point between p1 (u = 0) and p2 (u = 1): it follows the boundary's
/// curvature through a gap and never loops or cusps within a segment.
Eigen::Vector2d catmullRom(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                           const Eigen::Vector2d& p3, double u) {
  auto knot = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::max(std::sqrt((b - a).norm()), 1e-6);
  };
  const double t0 = 0.0, t1 = t0 + knot(p0, p1), t2 = t1 + knot(p1, p2), t3 = t2 + knot(p2, p3);
  const double t = t1 + u * (t2 - t1);
  const Eigen::Vector2d a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
  const Eigen::Vector2d a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
  const Eigen::Vector2d a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
  const Eigen::Vector2d b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
  const Eigen::Vector2d b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
  return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
}

/// The note of two sightings merged into one cone.
void noteMerged(MapReport& report, const std::string& side, const Cone& a, const Cone& b) {
  std::ostringstream note;
  note.precision(2);
  note << side << " cones" << lineOf(a) << lineOf(b) << " at " << where(a.position) << ", "
       << (b.position - a.position).norm() << " m apart: one cone seen twice, merged";
  report.notes.push_back(note.str());
  ++report.merged;
}

/// Second sightings are neighbours in the ordered loop: merged into their mean.
void mergeSightings(std::vector<Cone>& loop, double radius_m, const std::string& side, MapReport& report) {
  for (std::size_t i = 0; loop.size() > 3 && i < loop.size();) {
    const std::size_t j = (i + 1) % loop.size();
    if ((loop[j].position - loop[i].position).norm() >= radius_m) {
      ++i;
      continue;
    }
    noteMerged(report, side, loop[i], loop[j]);
    loop[i].position = 0.5 * (loop[i].position + loop[j].position);
    loop.erase(loop.begin() + static_cast<long>(j));
    if (j < i) --i;  // the loop's first cone went
  }
}

/// Median distance from a cone to its nearest neighbour of the same side (sweep over x).
double medianNearest(const std::vector<Cone>& cones) {
  std::vector<Eigen::Vector2d> p;
  for (const auto& c : cones) p.push_back(c.position);
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x(); });
  std::vector<double> nearest(p.size(), INFINITY);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size() && p[j].x() - p[i].x() < nearest[i]; ++j) {
      const double d = (p[j] - p[i]).norm();
      nearest[i] = std::min(nearest[i], d);
      nearest[j] = std::min(nearest[j], d);
    }
  for (std::size_t i = p.size(); i-- > 0;)  // the sweep only looked right: look left too
    for (std::size_t j = i; j-- > 0 && p[i].x() - p[j].x() < nearest[i];)
      nearest[i] = std::min(nearest[i], (p[j] - p[i]).norm());
  return median(nearest);
}

/// Cones of one side within radius_m of an earlier one are second sightings: merged into the
/// mean of their group, the first sighting's line kept. Before the cones are ordered (a
/// cone listed twice would make the loop touch itself).
std::vector<Cone> mergeNear(const std::vector<Cone>& cones, double radius_m, const std::string& side,
                            MapReport& report) {
  const std::size_t n = cones.size();
  std::vector<std::size_t> order(n), rank(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return cones[a].position.x() < cones[b].position.x(); });
  for (std::size_t k = 0; k < n; ++k) rank[order[k]] = k;
  std::vector<bool> gone(n, false);
  std::vector<Cone> out;
  for (std::size_t i = 0; i < n; ++i) {  // file order: the first sighting leads its group
    if (gone[i]) continue;
    Cone cone = cones[i];
    Eigen::Vector2d sum = cone.position;
    int count = 1;
    for (long dir : {-1L, 1L}) {
      for (long k = static_cast<long>(rank[i]) + dir; k >= 0 && k < static_cast<long>(n); k += dir) {
        const std::size_t j = order[static_cast<std::size_t>(k)];
        const double d = (cones[j].position - cone.position).norm();
        if (std::abs(cones[j].position.x() - cone.position.x()) >= radius_m) break;
        if (j <= i || gone[j] || d >= radius_m) continue;  // an earlier cone would have taken it
        gone[j] = true;
        sum += cones[j].position;
        ++count;
        noteMerged(report, side, cone, cones[j]);
      }
    }
    cone.position = sum / count;
    // the mean of independent sightings: the covariance of one over their number
    if (cone.covariance_m2) cone.covariance_m2 = *cone.covariance_m2 / count;
    out.push_back(cone);
  }
  return out;
}

/// A boundary through its cones; points bridging a gap know their link.
struct Bridged {
  Loop points;
  std::vector<long> link;  ///< per point: -1 at a cone, else the index of the link it bridges
  std::vector<std::size_t> cone;  ///< per point: the cone at it or before it
};

/// The loop through the cones. A link much longer than the map's others (thin evidence: cones
/// missing) follows the boundary's shape, the Catmull-Rom spline through its neighbours; the
/// others are the chords between their cones. Gaps beyond the rules' spacing are counted, the
/// largest kept, one too long to infer refused.
Bridged bridged(const std::vector<Cone>& loop, const std::string& side, double spacing_m,
                const MapRepairSettings& settings, MapReport& report) {
  const std::size_t n = loop.size();
  const double median_m = medianLink(loop);
  auto link = [&](std::size_t i) { return (loop[(i + 1) % n].position - loop[i % n].position).norm(); };
  Bridged out;
  for (std::size_t i = 0; i < n; ++i) {
    const Cone& c1 = loop[i];
    const Cone& c2 = loop[(i + 1) % n];
    const Eigen::Vector2d& p1 = c1.position;
    const Eigen::Vector2d& p2 = c2.position;
    const double length = (p2 - p1).norm();
    if (length > settings.max_cone_spacing_m) {
      ++report.gaps;
      if (length > report.largest_gap.length_m) report.largest_gap = {side, length, p1, p2, c1.line, c2.line};
    }
    out.points.push_back(p1);
    out.link.push_back(-1);
    out.cone.push_back(i);
    // thin evidence: longer than the map's links, or than its neighbours' where cones stand
    // closer (a tight bend); else the chord between its cones
    const double local_m = std::min(std::max(link(i + n - 1), link(i + 1)), median_m);
    if (!(length > kThinEvidenceLinks * local_m)) continue;
    const int steps = std::max(1, static_cast<int>(std::ceil(length / spacing_m)));
    for (int k = 1; k < steps; ++k) {
      out.points.push_back(catmullRom(loop[(i + n - 1) % n].position, p1, p2, loop[(i + 2) % n].position,
                                      static_cast<double>(k) / steps));
      out.link.push_back(static_cast<long>(i));
      out.cone.push_back(i);
    }
  }
  return out;
}

/// Each cone with a stated covariance moves into the track by `sigmas` standard deviations of
/// its position across its boundary (the chord of its neighbours' normal), towards the other
/// side, as far as the track stays as wide as the rules' narrowest; returns the largest move [m].
double keepClearOfUncertainty(std::vector<Cone>& own, const std::vector<Cone>& other, double sigmas,
                              double min_width_m) {
  if (!(sigmas > 0.0)) return 0.0;
  const std::size_t n = own.size();
  const Loop across = positions(other);
  std::vector<Eigen::Vector2d> moved(n);
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    moved[i] = own[i].position;
    if (!own[i].covariance_m2) continue;
    const Eigen::Vector2d chord = own[(i + 1) % n].position - own[(i + n - 1) % n].position;
    if (!(chord.norm() > 0.0)) continue;
    const PolylinePoint opposite = closestPoint(across, own[i].position);
    Eigen::Vector2d normal = Eigen::Vector2d(-chord.y(), chord.x()).normalized();
    if ((opposite.point - own[i].position).dot(normal) < 0.0) normal = -normal;
    const double sd = std::sqrt(std::max(0.0, normal.dot(*own[i].covariance_m2 * normal)));
    // never narrower than the rules' track on this side's share (both sides may move)
    const double room_m = 0.5 * (opposite.distance - min_width_m);
    const double move_m = std::clamp(sigmas * sd, 0.0, std::max(0.0, room_m));
    moved[i] += move_m * normal;
    largest = std::max(largest, move_m);
  }
  for (std::size_t i = 0; i < n; ++i) own[i].position = moved[i];
  return largest;
}

struct SideOf {
  std::vector<Cone>* own;
  std::vector<Cone>* other;
  const char* name;
  const char* other_name;
};

/// A cone far off the chord of its own neighbours and nearer the other boundary stands on the
/// wrong side: it joins the other boundary when it is on it, else it bounds nothing. The worst
/// first, each decision on the boundaries as the previous ones left them.
void fixSides(std::vector<Cone>& left, std::vector<Cone>& right, const std::string& file, double merge_left_m,
              double merge_right_m, const MapRepairSettings& settings, MapReport& report) {
  const int limit = std::max(2, static_cast<int>(std::ceil(settings.max_repaired_share *
                                                           static_cast<double>(left.size() + right.size()))));
  struct Candidate {
    SideOf side{nullptr, nullptr, "", ""};
    std::size_t index = 0;
    double own_m = 0.0, other_m = 0.0;
    PolylinePoint on_other;
  };
  for (int repairs = 0;; ++repairs) {
    // On the other boundary: the clearest case first (nearest it for how far off its own it
    // is), as a spike it makes in its own boundary may put the other side's cones near it
    // off. Failing that, on neither boundary (far off both): the farthest first.
    Candidate resided, skipped;
    double resided_ratio = INFINITY;
    for (const SideOf side : {SideOf{&left, &right, "blue", "yellow"}, SideOf{&right, &left, "yellow", "blue"}}) {
      const std::vector<Cone>& own = *side.own;
      const std::size_t n = own.size();
      if (n < 4) continue;
      const Loop other = positions(*side.other);
      // the other side as its bridged curve: near the chord of its gap is not on it
      MapReport scratch;
      const Loop other_curve = bridged(*side.other, "", kBridgeSpacing_m, settings, scratch).points;
      for (std::size_t i = 0; i < n; ++i) {
        auto at = [&](long k) -> const Eigen::Vector2d& {
          return own[static_cast<std::size_t>((static_cast<long>(i + n) + k) % static_cast<long>(n))].position;
        };
        double d_own = distanceToSegment(at(0), at(-1), at(1));
        PolylinePoint q = closestPoint(other_curve, own[i].position);
        // two colour errors side by side hide each other from their neighbours' chord: a cone
        // on the other boundary (no real track is that narrow) is judged past its neighbour
        if (d_own <= kMisplacedMin_m && q.distance <= kOnBoundaryMin_m && n >= 6)
          d_own = std::max(distanceToSegment(at(0), at(-2), at(1)), distanceToSegment(at(0), at(-1), at(2)));
        if (d_own <= kMisplacedMin_m) continue;
        if (q.distance >= d_own) continue;
        q.segment = closestPoint(other, own[i].position).segment;  // where it would join the cones
        if (q.distance <= std::max(kOnBoundaryMin_m, kOnBoundaryShare * d_own)) {
          if (q.distance / d_own < resided_ratio) {
            resided_ratio = q.distance / d_own;
            resided = {side, i, d_own, q.distance, q};
          }
        } else if (q.distance > settings.max_cone_spacing_m && d_own > skipped.own_m) {
          skipped = {side, i, d_own, q.distance, q};
        }
      }
    }
    const bool reside = resided.side.own != nullptr;
    const Candidate& worst = reside ? resided : skipped;
    if (worst.side.own == nullptr) return;
    std::vector<Cone>& own = *worst.side.own;
    const Cone cone = own[worst.index];
    if (repairs >= limit) {
      std::ostringstream msg;
      msg << "more than " << limit << " cones stand off their side's boundary (the last, the " << worst.side.name
          << " cone at " << where(cone.position)
          << "): the blue and yellow boundaries cross or swap sides there, not a few colour errors";
      throw InputError(file, cone.line, msg.str());
    }
    own.erase(own.begin() + static_cast<long>(worst.index));
    std::ostringstream note;
    note.precision(2);
    note << worst.side.name << " cone" << lineOf(cone) << " at " << where(cone.position) << " is " << worst.own_m
         << " m off its boundary and " << worst.other_m << " m from the " << worst.side.other_name << " one: ";
    if (reside) {
      std::vector<Cone>& other = *worst.side.other;
      other.insert(other.begin() + static_cast<long>(worst.on_other.segment + 1), cone);
      note << "its colour is wrong, it bounds the " << worst.side.other_name << " side";
      ++report.resided;
      report.notes.push_back(note.str());
      // a cone seen in both colours is now seen twice on one side
      const double radius = worst.side.other == &left ? merge_left_m : merge_right_m;
      mergeSightings(other, radius, worst.side.other_name, report);
    } else {
      note << "it is on neither boundary, skipped";
      ++report.skipped;
      report.notes.push_back(note.str());
    }
  }
}

/// Robust sd of the cones about the smooth curve through their neighbours (each left out of its
/// own curve): the map's scatter, survey or mapping noise.
double scatter_m(const std::vector<Cone>& loop, double max_link_m) {
  const std::size_t n = loop.size();
  if (n < 2 * kScatterSamplesMin) return 0.0;
  std::vector<double> residuals;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = [&](long k) -> const Eigen::Vector2d& {
      return loop[static_cast<std::size_t>((static_cast<long>(i) + k + static_cast<long>(n)) % static_cast<long>(n))]
          .position;
    };
    bool regular = true;
    for (long k = -2; k < 2; ++k) regular = regular && (p(k + 1) - p(k)).norm() <= max_link_m;
    if (!regular) continue;
    const Eigen::Vector2d chord = p(1) - p(-1);
    const Eigen::Vector2d normal = Eigen::Vector2d(-chord.y(), chord.x()).normalized();
    double best = INFINITY, signed_best = 0.0;
    for (int j = 0; j <= 32; ++j) {
      const Eigen::Vector2d q = catmullRom(p(-2), p(-1), p(1), p(2), j / 32.0);
      const double d = (p(0) - q).norm();
      if (d < best) {
        best = d;
        signed_best = (p(0) - q).dot(normal) >= 0.0 ? d : -d;
      }
    }
    residuals.push_back(signed_best);
  }
  if (static_cast<int>(residuals.size()) < kScatterSamplesMin) return 0.0;
  const double mid = median(residuals);
  for (double& r : residuals) r = std::abs(r - mid);
  // MAD -> sd, and the left-out cone's residual also carries its curve's error (weights of the
  // four neighbours at the middle: 1 + 2 (9^2 + 1^2) / 16^2 = 1.64 times the variance)
  return 1.4826 * median(residuals) / std::sqrt(1.64);
}

/// A gap too long to infer -> InputError naming its cones.
void checkGaps(const std::vector<Cone>& loop, const std::string& side, const std::string& file,
               const MapRepairSettings& settings) {
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Cone& c1 = loop[i];
    const Cone& c2 = loop[(i + 1) % loop.size()];
    const double length = (c2.position - c1.position).norm();
    if (length <= settings.max_gap_m) continue;
    std::ostringstream msg;
    msg.precision(3);
    msg << "the " << side << " boundary has no cone for " << length << " m, from the cone at " << where(c1.position)
        << lineOf(c1) << " to the one at " << where(c2.position) << lineOf(c2) << ": too long to infer (at most "
        << settings.max_gap_m << " m)";
    throw InputError(file, c1.line, msg.str());
  }
}

/// Where the other boundary is better seen (a link between two of its cones, or a gap at most
/// half this one's), a gap's bridging points lie beside it at the track's width at the gap's two
/// cones, interpolated between them: the two edges of a track run side by side. Elsewhere the
/// spline through the cones stays, the shift blended towards it. No point is nearer the other
/// side than the gap's cones are, nor farther than they are (interpolated between them: where
/// both sides miss cones, neither side's spline shows the bend), and each keeps clear of what no
/// cone shows in proportion to its distance from the nearest seen cone (an unseen apex narrows
/// the track).
/// Each shift not known, linearly between the known ones around it (the first and last are known).
void interpolateUnknown(std::vector<Eigen::Vector2d>& shift, const std::vector<bool>& known) {
  for (std::size_t j = 1, last = 0; j < shift.size(); ++j) {
    if (!known[j]) continue;
    for (std::size_t u = last + 1; u < j; ++u)
      shift[u] = shift[last] + (shift[j] - shift[last]) * (static_cast<double>(u - last) / static_cast<double>(j - last));
    last = j;
  }
}

Loop followingTheOtherSide(const Bridged& side, const std::vector<Cone>& cones, const Loop& other_points,
                           const Bridged& other, const std::vector<Cone>& other_cones) {
  const std::size_t m = other.points.size();
  // the length of the other side's gap a point of it bridges (0 at a seen link)
  auto gapAt = [&](std::size_t k) {
    if (other.link[k] < 0) return 0.0;
    const auto i = static_cast<std::size_t>(other.link[k]);
    return (other_cones[(i + 1) % other_cones.size()].position - other_cones[i].position).norm();
  };
  // the other side near p where it is better seen than this side's gap of gap_m (seen, or a gap
  // of at most half that); nullopt where it is as much inferred
  double gap_m = 0.0;
  auto seenAcross = [&](const Eigen::Vector2d& p) -> std::optional<PolylinePoint> {
    const PolylinePoint q = closestPoint(other_points, p);
    if (std::max(gapAt(q.segment), gapAt((q.segment + 1) % m)) > kBetterSeen * gap_m) return std::nullopt;
    return q;
  };
  Loop out = side.points;
  const std::size_t n = out.size();
  for (std::size_t k = 0; k < n;) {
    const long i = side.link[k];
    if (i < 0) {
      ++k;
      continue;
    }
    // one gap: points [k, end) between its two cones
    std::size_t end = k;
    while (end < n && side.link[end] == i) ++end;
    gap_m = (cones[static_cast<std::size_t>(i + 1) % cones.size()].position - cones[static_cast<std::size_t>(i)].position).norm();
    // the track's width at the gap's two cones, where the other side is seen there
    double width_at[2] = {NAN, NAN};
    for (int e = 0; e < 2; ++e)
      if (const auto q = seenAcross(cones[static_cast<std::size_t>(i + e) % cones.size()].position))
        width_at[e] = q->distance;
    if (std::isnan(width_at[0])) width_at[0] = width_at[1];
    if (std::isnan(width_at[1])) width_at[1] = width_at[0];
    // the shift from the spline to the other side's shape where that is seen; in between and
    // towards the gap's cones (shift 0) it is interpolated, so the boundary has no step
    const std::size_t count = end - k;
    std::vector<Eigen::Vector2d> shift(count + 2, Eigen::Vector2d::Zero());
    std::vector<bool> known(count + 2, false);
    known.front() = known.back() = true;
    if (!std::isnan(width_at[0]))
      for (std::size_t j = 0; j < count; ++j) {
        const auto across = seenAcross(out[k + j]);
        if (!across || across->distance < kBridgeSpacing_m) continue;
        const double u = static_cast<double>(j + 1) / static_cast<double>(count + 1);
        const double width_m = (1.0 - u) * width_at[0] + u * width_at[1];
        const Eigen::Vector2d beside = across->point + (out[k + j] - across->point) * (width_m / across->distance);
        shift[j + 1] = beside - out[k + j];
        known[j + 1] = true;
      }
    interpolateUnknown(shift, known);
    // and what no cone shows is kept clear of in proportion to how far it is from one seen
    const Eigen::Vector2d& p1 = cones[static_cast<std::size_t>(i)].position;
    const Eigen::Vector2d& p2 = cones[static_cast<std::size_t>(i + 1) % cones.size()].position;
    // the track is never narrower there than it is seen at the gap's cones, nor wider than
    // there (interpolated between them): what no cone shows is not counted on
    const double across_m[2] = {closestPoint(other_points, p1).distance, closestPoint(other_points, p2).distance};
    const double floor_m = std::min(across_m[0], across_m[1]);
    for (std::size_t j = 0; j < count; ++j) {
      Eigen::Vector2d& q = out[k + j];
      q += shift[j + 1];
      const PolylinePoint across = closestPoint(other_points, q);
      const double u = static_cast<double>(j + 1) / static_cast<double>(count + 1);
      const double ceiling_m = std::max(floor_m, (1.0 - u) * across_m[0] + u * across_m[1]);
      if (across.distance > 1e-9 && (across.distance < floor_m || across.distance > ceiling_m))
        q = across.point + (q - across.point) * (std::clamp(across.distance, floor_m, ceiling_m) / across.distance);
      const Eigen::Vector2d inward = closestPoint(other_points, q).point - q;
      const double unseen_m = std::min((q - p1).norm(), (q - p2).norm());
      if (inward.norm() > 1e-9) q += std::min(kUnseenMargin * unseen_m, 0.25 * inward.norm()) * inward.normalized();
    }
    k = end;
  }
  return out;
}

void checkEnoughCones(std::size_t left, std::size_t right, const std::string& file) {
  if (left < 3 || right < 3)
    throw InputError(file, 0, "at least 3 blue and 3 yellow cones are needed (found " + std::to_string(left) +
                                  " and " + std::to_string(right) + ")");
}

/// What no repair mends in the cones as read: one colour only, too few, a cone of both colours.
void checkBothSides(const ConeMap& map) {
  if (map.left.empty() || map.right.empty()) {
    std::ostringstream msg;
    msg << "cones of only one colour (" << map.left.size() << " blue/left, " << map.right.size()
        << " yellow/right): both boundaries are needed";
    throw InputError(map.file, 0, msg.str());
  }
  checkEnoughCones(map.left.size(), map.right.size(), map.file);
  // A cone of both colours at one place is a broken file, not a mapping error.
  for (const auto& b : map.left)
    for (const auto& y : map.right)
      if ((b.position - y.position).norm() < kCoincident_m)
        throw InputError(map.file, y.line,
                         describe("yellow", y) + " is also a blue cone" +
                             (b.line > 0 ? " (line " + std::to_string(b.line) + ")" : "") + ": the boundaries touch");
}

}  // namespace

BoundaryLoops repairConeMap(const ConeMap& map, const MapRepairSettings& settings) {
  const std::string& file = map.file;
  BoundaryLoops result;
  MapReport& report = result.report;
  report.cones_read = static_cast<int>(map.left.size() + map.right.size());
  checkBothSides(map);

  // 1. Second sightings merged, then each side in driving order.
  const double merge_left_m = std::min(settings.merge_radius_m, 0.3 * medianNearest(map.left));
  const double merge_right_m = std::min(settings.merge_radius_m, 0.3 * medianNearest(map.right));
  std::vector<Cone> left = mergeNear(map.left, merge_left_m, "blue", report);
  std::vector<Cone> right = mergeNear(map.right, merge_right_m, "yellow", report);
  checkEnoughCones(left.size(), right.size(), file);
  left = orderedLoop(left, file, "blue");
  right = orderedLoop(right, file, "yellow");
  // Bounds the work below by what a real track needs.
  for (const auto* side : {&left, &right})
    if (perimeter(positions(*side)) > kMaxLapLength_m) {
      std::ostringstream msg;
      msg << "the " << (side == &left ? "blue" : "yellow") << " boundary is " << perimeter(positions(*side))
          << " m long, longer than any track (at most " << kMaxLapLength_m << " m)";
      throw InputError(file, 0, msg.str());
    }

  // 2. Blue on the left: driving counter-clockwise puts the left boundary inside.
  const Loop l0 = positions(left), r0 = positions(right);
  const bool ccw = std::abs(signedArea(l0)) < std::abs(signedArea(r0));
  if ((signedArea(l0) > 0.0) != ccw) std::reverse(left.begin(), left.end());
  if ((signedArea(r0) > 0.0) != ccw) std::reverse(right.begin(), right.end());

  // 3. Colour errors.
  fixSides(left, right, file, merge_left_m, merge_right_m, settings, report);
  checkEnoughCones(left.size(), right.size(), file);

  // 4. What no repair can mend: a boundary missing over a long stretch (boundaries that cross:
  // below, once the gaps are bridged).
  checkGaps(left, "blue", file, settings);
  checkGaps(right, "yellow", file, settings);
  // 5. Cones the map states uncertain are taken into the track by that uncertainty.
  report.uncertainty_margin_m =
      std::max(keepClearOfUncertainty(left, right, settings.uncertainty_margin_sigmas, settings.min_track_width_m),
               keepClearOfUncertainty(right, left, settings.uncertainty_margin_sigmas, settings.min_track_width_m));

  // 6. The map's scatter, then each boundary as a smooth curve with its gaps bridged.
  report.scatter_left_m = scatter_m(left, settings.max_cone_spacing_m);
  report.scatter_right_m = scatter_m(right, settings.max_cone_spacing_m);
  report.scatter_margin_left_m = settings.scatter_margin_sigmas * report.scatter_left_m;
  report.scatter_margin_right_m = settings.scatter_margin_sigmas * report.scatter_right_m;
  const double spacing_m =
      std::max(kBridgeSpacing_m, (perimeter(positions(left)) + perimeter(positions(right))) / kMaxBridgePoints);
  const Bridged left_curve = bridged(left, "blue", spacing_m, settings, report);
  const Bridged right_curve = bridged(right, "yellow", spacing_m, settings, report);
  // one after the other: where both sides miss cones, each inferred from the other's inference
  // would narrow the track twice
  result.left = followingTheOtherSide(left_curve, left, right_curve.points, right_curve, right);
  result.right = followingTheOtherSide(right_curve, right, result.left, left_curve, left);
  // boundaries that cross, as inferred (a gap's chord may cut across a corner its curve keeps to)
  if (const auto hit = findCrossing(result.left, result.right)) {
    const Cone& b = left[left_curve.cone[hit->first]];
    const Cone& y = right[right_curve.cone[hit->second]];
    throw InputError(file, b.line,
                     "the blue and yellow boundaries cross near " + where(result.left[hit->first]) +
                         " (after the blue cone at " + where(b.position) + lineOf(b) + " and the yellow cone at " +
                         where(y.position) + lineOf(y) + ")");
  }
  report.cones_used = static_cast<int>(left.size() + right.size());
  return result;
}

}  // namespace codrive::track
