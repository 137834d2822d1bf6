// The bundled tracks meet their specification.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "track/reference_path.hpp"
#include "track_test_support.hpp"

namespace codrive::track {
namespace {

struct Region {
  double begin, end, turn_rad;
};

/// Maximal runs of s (step ds) where pred(kappa) holds, with the heading change over each.
template <class Pred>
std::vector<Region> regions(const ReferencePath& p, Pred pred, double ds = 0.1) {
  std::vector<Region> out;
  bool inside = false;
  for (double s = 0.0; s < p.length(); s += ds) {
    const double k = p.curvature(s);
    if (pred(k)) {
      if (!inside) out.push_back({s, s, 0.0});
      inside = true;
      out.back().end = s;
      out.back().turn_rad += k * ds;
    } else {
      inside = false;
    }
  }
  return out;
}

TEST(DefaultCircuit, MeetsTheGeometrySpecification) {
  const ReferencePath p = loadTrack(testing::bundledTrack("default_circuit.csv"));
  EXPECT_EQ(p.name(), "default_circuit");
  EXPECT_GE(p.length(), 250.0);
  EXPECT_LE(p.length(), 500.0);
  EXPECT_TRUE(p.clockwise());
  EXPECT_LT(p.position(0.0).norm(), 0.05);
  EXPECT_NEAR(p.heading(0.0), 0.0, 0.01);
  double kmax = 0.0, total_turn = 0.0;
  for (double s = 0.0; s < p.length(); s += 0.05) {
    kmax = std::max(kmax, std::abs(p.curvature(s)));
    total_turn += 0.05 * p.curvature(s);
    ASSERT_GE(p.widthLeft(s), 1.75);
    ASSERT_GE(p.widthRight(s), 1.75);
  }
  EXPECT_GE(1.0 / kmax, 4.5);
  EXPECT_NEAR(total_turn, -core::kTwoPi, 0.01);

  // At least two hairpins (tight turns of about 180 degrees), a chicane (left-right-left within
  // a short distance) and long straights.
  const auto tight = regions(p, [](double k) { return std::abs(k) > 0.1; });
  int hairpins = 0;
  for (const auto& r : tight) hairpins += std::abs(r.turn_rad) > 2.6;
  EXPECT_GE(hairpins, 2);
  const auto bends = regions(p, [](double k) { return std::abs(k) > 0.02; });
  bool chicane = false;
  for (std::size_t i = 0; i + 2 < bends.size(); ++i) {
    const bool alternate = bends[i].turn_rad * bends[i + 1].turn_rad < 0 &&
                           bends[i + 1].turn_rad * bends[i + 2].turn_rad < 0;
    chicane = chicane || (alternate && bends[i + 2].end - bends[i].begin < 50.0 &&
                          std::abs(bends[i + 1].turn_rad) > 1.0);
  }
  EXPECT_TRUE(chicane);
  const auto straights = regions(p, [](double k) { return std::abs(k) < 0.005; });
  int long_straights = 0;
  for (const auto& r : straights) long_straights += r.end - r.begin > 25.0;
  EXPECT_GE(long_straights, 2);

  // Separate parts of the circuit keep their edges apart (no shared tarmac).
  const auto& knots = p.knots();
  for (std::size_t i = 0; i < knots.size(); i += 2) {
    for (std::size_t j = i + 1; j < knots.size(); j += 2) {
      if (std::abs(p.deltaS(knots[i], knots[j])) < 25.0) continue;
      const double gap = (p.position(knots[i]) - p.position(knots[j])).norm();
      const double needed = std::max(p.widthLeft(knots[i]), p.widthRight(knots[i])) +
                            std::max(p.widthLeft(knots[j]), p.widthRight(knots[j])) + 2.0;
      ASSERT_GT(gap, needed) << "s = " << knots[i] << " and " << knots[j];
    }
  }
}

TEST(CircleR15, MeetsTheSpecification) {
  const ReferencePath p = loadTrack(testing::bundledTrack("circle_r15.csv"));
  EXPECT_FALSE(p.clockwise());
  EXPECT_NEAR(p.length(), core::kTwoPi * 15.0, 1e-4 * core::kTwoPi * 15.0);
  for (double s = 0.0; s < p.length(); s += 0.25) {
    EXPECT_NEAR(p.curvature(s), 1.0 / 15.0, 0.005 / 15.0);
    // Smoothing pulls the centre 0.8 mm inwards; the widths follow so the edges stay put.
    EXPECT_NEAR(p.widthLeft(s), 2.0, 1e-3);
    EXPECT_NEAR(p.widthRight(s), 2.0, 1e-3);
  }
}

}  // namespace
}  // namespace codrive::track
