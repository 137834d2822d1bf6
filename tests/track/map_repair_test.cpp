// The map builder: what a mapping run gets wrong is repaired and said, what cannot be repaired
// is refused naming where.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.hpp"
#include "track/body_clearance.hpp"
#include "track/map_errors.hpp"
#include "track/reference_path.hpp"
#include "track_test_support.hpp"

namespace codrive::track {
namespace {

constexpr double kFullTurn_rad = 6.283185307179586;

/// A counter-clockwise ring: blue (left) on radius r_in, yellow on r_out, cones about
/// `spacing_m` apart; lines numbered as a file would (blue first, from line 2).
Cone cone(const Eigen::Vector2d& p, int line) {
  Cone c;
  c.position = p;
  c.line = line;
  return c;
}

ConeMap ring(double r_in = 12.0, double r_out = 16.0, double spacing_m = 3.0) {
  ConeMap m;
  m.file = "ring.csv";
  int line = 2;
  const int n_in = static_cast<int>(std::round(kFullTurn_rad * r_in / spacing_m));
  const int n_out = static_cast<int>(std::round(kFullTurn_rad * r_out / spacing_m));
  for (int i = 0; i < n_in; ++i)
    m.left.push_back(cone(r_in * Eigen::Vector2d(std::cos(kFullTurn_rad * i / n_in), std::sin(kFullTurn_rad * i / n_in)), line++));
  for (int i = 0; i < n_out; ++i)
    m.right.push_back(cone(r_out * Eigen::Vector2d(std::cos(kFullTurn_rad * i / n_out), std::sin(kFullTurn_rad * i / n_out)), line++));
  return m;
}

TrackOptions noMargin() {
  TrackOptions o;
  o.safety_margin_m = 0.0;
  return o;
}

/// The repaired track's left widths are the exact map's, metre by metre (within 5 cm).
void expectLeftWidthsOf(const ReferencePath& exact, const ReferencePath& path) {
  for (double s = 0.0; s < path.length(); s += 1.0)
    EXPECT_NEAR(path.widthLeft(s), exact.widthLeft(exact.project(path.position(s).x(), path.position(s).y()).s_m), 0.05)
        << "s = " << s;
}

TEST(MapRepair, ConesSeenTwiceAreMergedAndSaid) {
  ConeMap m = ring();
  const ReferencePath exact = trackFromCones(m, noMargin());
  // every fourth cone seen again 0.2 m off, listed at the end as a mapping run appends it
  const std::size_t n = m.left.size();
  for (std::size_t i = 0; i < n; i += 4) m.left.push_back(cone(m.left[i].position + Eigen::Vector2d(0.2, 0.0), 100 + static_cast<int>(i)));
  const ReferencePath path = trackFromCones(m, noMargin());
  ASSERT_TRUE(path.mapReport().has_value());
  const MapReport& r = *path.mapReport();
  EXPECT_EQ(r.merged, static_cast<int>((n + 3) / 4));
  EXPECT_EQ(r.cones_read, static_cast<int>(m.left.size() + m.right.size()));
  EXPECT_EQ(r.cones_used, static_cast<int>(n + m.right.size()));
  EXPECT_NE(r.notes.front().find("seen twice"), std::string::npos) << r.notes.front();
  EXPECT_NEAR(path.length(), exact.length(), 0.005 * exact.length());
}

TEST(MapRepair, AConeOfTheWrongColourBoundsTheSideItStandsOn) {
  ConeMap m = ring();
  const ReferencePath exact = trackFromCones(m, noMargin());
  // one cone each way, listed with the other colour
  const Cone blue = m.left[5], yellow = m.right[17];
  m.left.erase(m.left.begin() + 5);
  m.right.erase(m.right.begin() + 17);
  m.right.push_back(blue);
  m.left.push_back(yellow);
  const ReferencePath path = trackFromCones(m, noMargin());
  const MapReport& r = *path.mapReport();
  EXPECT_EQ(r.resided, 2);
  EXPECT_EQ(r.skipped, 0);
  std::set<int> named;
  for (const auto& note : r.notes)
    for (int line : {blue.line, yellow.line})
      if (note.find("(line " + std::to_string(line) + ")") != std::string::npos && note.find("colour is wrong") != std::string::npos)
        named.insert(line);
  EXPECT_EQ(named.size(), 2u);
  expectLeftWidthsOf(exact, path);
}

TEST(MapRepair, TwoConesOfTheWrongColourListedTogetherAreBothFound) {
  ConeMap m = ring();
  const ReferencePath exact = trackFromCones(m, noMargin());
  // two neighbouring blue cones appended to the yellow list, each the other's list neighbour
  const Cone a = m.left[5], b = m.left[6];
  m.left.erase(m.left.begin() + 5, m.left.begin() + 7);
  m.right.push_back(a);
  m.right.push_back(b);
  const ReferencePath path = trackFromCones(m, noMargin());
  const MapReport& r = *path.mapReport();
  EXPECT_EQ(r.resided, 2);
  EXPECT_EQ(r.skipped, 0);
  expectLeftWidthsOf(exact, path);
}

TEST(MapRepair, AGapWhereBothSidesMissConesIsNoWiderThanAtItsCones) {
  // a 4 m track that swings 2 m outwards over a sixth of the ring; at the apex of the swing the
  // map misses two blue cones and one yellow one: neither side is seen well enough to guide the
  // other, and the blue spline through the cones before and after cuts the swing
  ConeMap m = ring(12.0, 16.0, 3.0);
  auto swing = [](std::vector<Cone>& side) {
    for (Cone& c : side) {
      const double a = std::atan2(c.position.y(), c.position.x());
      const double r = c.position.norm() + (a > 1.0 && a < 2.0 ? 2.0 * std::pow(std::sin((a - 1.0) * 3.141592653589793), 2) : 0.0);
      c.position = r * c.position.normalized();
    }
  };
  swing(m.left);
  swing(m.right);
  const Eigen::Vector2d apex = 15.0 * Eigen::Vector2d(std::cos(1.5), std::sin(1.5));
  auto miss_nearest = [&](std::vector<Cone>& side, std::size_t count) {
    std::sort(side.begin(), side.end(), [&](const Cone& x, const Cone& y) { return (x.position - apex).norm() < (y.position - apex).norm(); });
    side.erase(side.begin(), side.begin() + static_cast<long>(count));
    std::sort(side.begin(), side.end(), [](const Cone& x, const Cone& y) { return x.line < y.line; });
  };
  miss_nearest(m.left, 2);
  miss_nearest(m.right, 1);
  const ReferencePath path = trackFromCones(m, noMargin());
  EXPECT_EQ(path.mapReport()->gaps, 2);
  // the track there no wider than it is seen at the gaps' cones (4 m)
  for (double da = -0.1; da <= 0.1; da += 0.05) {
    const Eigen::Vector2d p = 15.0 * Eigen::Vector2d(std::cos(1.5 + da), std::sin(1.5 + da));
    const double s = path.project(p.x(), p.y()).s_m;
    EXPECT_LT(path.widthLeft(s) + path.widthRight(s), 4.0) << "at " << 1.5 + da << " rad";
  }
}

TEST(MapRepair, AGapFollowsTheBoundarysShapeNotItsChord) {
  ConeMap m = ring(12.0, 16.0, 3.0);
  // three inner cones missing: their chord would cut 9 m / 12 m into the infield by 0.8 m
  const Eigen::Vector2d missing = m.left[10].position;
  m.left.erase(m.left.begin() + 9, m.left.begin() + 12);
  const ReferencePath path = trackFromCones(m, noMargin());
  const MapReport& r = *path.mapReport();
  EXPECT_EQ(r.gaps, 1);
  EXPECT_GT(r.largest_gap.length_m, 11.0);
  EXPECT_EQ(r.largest_gap.side, "blue");
  // the inner edge there stays on the circle through the cones (never inside it, into the
  // infield, by more than the polyline's sag between real cones: 3^2 / (8 * 12) = 0.09 m)
  const double s_gap = path.project(missing.x(), missing.y()).s_m;
  for (double ds = -4.0; ds <= 4.0; ds += 0.5) {
    const double s = path.wrap(s_gap + ds);
    const double r_edge = path.toCartesian(s, path.widthLeft(s)).norm();
    EXPECT_GT(r_edge, 12.0 - 0.12) << "s = " << s;
    EXPECT_LT(r_edge, 12.0 + 0.3) << "s = " << s;
  }
}

TEST(MapRepair, OneSideMissingFor30MetresIsRefusedNamingWhere) {
  ConeMap m = ring(30.0, 34.0, 3.0);
  // eleven yellow cones in a row: 36 m without a boundary
  const Cone before = m.right[19];
  m.right.erase(m.right.begin() + 20, m.right.begin() + 31);
  try {
    trackFromCones(m, noMargin());
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), before.line) << e.what();
    EXPECT_NE(e.message().find("yellow boundary has no cone for"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("too long to infer"), std::string::npos) << e.what();
  }
}

TEST(MapRepair, BoundariesCrossingOverAWholeCornerAreRefusedNamingWhere) {
  ConeMap m = ring(12.0, 16.0, 3.0);
  // a whole stretch of the yellow boundary surveyed inside the blue one: a run of cones
  // consistent among themselves, no colour error a single cone explains
  for (std::size_t i = 8; i < 16; ++i) m.right[i].position *= 10.0 / 16.0;
  try {
    trackFromCones(m, noMargin());
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("cross"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("near ("), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
  }
}

TEST(MapRepair, ExactMapsNeedNoRepair) {
  for (const char* name : {"fsg2019", "fsg2023", "fse2023", "fss2019", "fsi_fssim"}) {
    const ReferencePath p = loadTrack(testing::bundledTrack(std::string(name) + "_cones.csv"));
    ASSERT_TRUE(p.mapReport().has_value()) << name;
    EXPECT_EQ(p.mapReport()->merged + p.mapReport()->resided + p.mapReport()->skipped, 0) << name;
    EXPECT_LT(p.mapReport()->largest_gap.length_m, 5.5) << name;  // surveyed: up to 5.3 m
  }
}

TEST(MapErrors, PerturbationIsReproducibleAndHasTheShares) {
  const ConeMap truth = *readConeMapFile(testing::bundledTrack("fsg2023_cones.csv"));
  const MapErrors e{0.15, 0.15, 0.10, 2};
  const ConeMap a = perturbConeMap(truth, e, 7), b = perturbConeMap(truth, e, 7), c = perturbConeMap(truth, e, 8);
  ASSERT_EQ(a.left.size(), b.left.size());
  for (std::size_t i = 0; i < a.left.size(); ++i) EXPECT_EQ(a.left[i].position, b.left[i].position);
  EXPECT_NE(a.left.size() + 1000 * a.right.size(), c.left.size() + 1000 * c.right.size());
  // 194 cones: about 15 % missed, 10 % of those seen twice
  const double expected = static_cast<double>(truth.left.size() + truth.right.size()) * 0.85 * 1.10;
  EXPECT_NEAR(static_cast<double>(a.left.size() + a.right.size()), expected, 0.1 * expected);
  EXPECT_THROW(perturbConeMap(truth, {-1.0, 0.0, 0.0, 0}, 1), std::invalid_argument);
}

TEST(MapErrors, EveryRandomMapBuildsOrIsRefusedWithAReason) {
  // Never a crash or another exception: a map is repaired, or refused as bad input.
  for (const char* name : {"fsg2019", "fsg2023", "fse2023", "fss2019", "fsi_fssim"}) {
    const ConeMap truth = *readConeMapFile(testing::bundledTrack(std::string(name) + "_cones.csv"));
    for (std::uint64_t seed = 100; seed < 120; ++seed) {
      const ConeMap m = perturbConeMap(truth, {0.15, 0.15, 0.10, 2}, seed);
      TrackOptions o;
      o.safety_margin_m = kStackTrackMargin_m;
      try {
        const ReferencePath p = trackFromCones(m, o);
        EXPECT_GT(p.length(), 100.0);
      } catch (const InputError& e) {
        EXPECT_FALSE(e.message().empty());
      }
    }
  }
}

TEST(BodyClearance, RectangleAgainstADisc) {
  const BodyFootprint body{1.45, 0.70};
  const WorldCone ahead{{3.0, 0.0}, 0.114, ConeClass::kBlue, 0};
  EXPECT_NEAR(bodyClearance_m(0.0, 0.0, 0.0, body, ahead), 3.0 - 1.45 - 0.114, 1e-12);
  // turned 90 degrees: the cone is beside the body
  EXPECT_NEAR(bodyClearance_m(0.0, 0.0, kFullTurn_rad / 4.0, body, ahead), 3.0 - 0.70 - 0.114, 1e-12);
  // off the corner diagonally
  const WorldCone corner{{1.45 + 0.3, 0.70 + 0.4}, 0.1, ConeClass::kYellow, 0};
  EXPECT_NEAR(bodyClearance_m(0.0, 0.0, 0.0, body, corner), 0.5 - 0.1, 1e-12);
  // under the body: negative, by how deep
  const WorldCone under{{0.5, 0.0}, 0.1, ConeClass::kYellow, 0};
  EXPECT_NEAR(bodyClearance_m(0.0, 0.0, 0.0, body, under), -0.70 - 0.1, 1e-12);
  // the index finds the nearest along a path
  const ConeIndex index({ahead, corner});
  const auto r = smallestClearance({-10.0, -5.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, body, index);
  ASSERT_TRUE(r.any);
  EXPECT_EQ(r.pose_index, 2u);
  EXPECT_NEAR(r.clearance_m, 0.4, 1e-12);
}

}  // namespace
}  // namespace codrive::track
