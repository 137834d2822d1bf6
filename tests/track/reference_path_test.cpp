// Geometry of the arc-length spline: circle reproduction, arc-length parameter, derivatives.
#include "track/reference_path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/angles.hpp"
#include "track/centreline_csv.hpp"
#include "track_test_support.hpp"

namespace codrive::track {
namespace {

using core::kPi;
using core::kTwoPi;

TEST(ReferencePath, CircleFileIsReproduced) {
  const ReferencePath p = loadTrack(testing::bundledTrack("circle_r15.csv"));
  EXPECT_EQ(p.name(), "circle_r15");
  EXPECT_NEAR(p.length() / (kTwoPi * 15.0), 1.0, 1e-4);
  EXPECT_FALSE(p.clockwise());
  for (double s = 0.0; s < p.length(); s += 0.1) {
    EXPECT_NEAR(p.curvature(s) * 15.0, 1.0, 0.005) << "s = " << s;
    EXPECT_NEAR((p.position(s) - Eigen::Vector2d(0.0, 15.0)).norm(), 15.0, 2e-3);
    // Smoothing pulls the centre 0.8 mm inwards; the widths follow so the edges stay put.
    EXPECT_NEAR(p.widthLeft(s), 2.0, 1e-3);
    EXPECT_NEAR(p.widthRight(s), 2.0, 1e-3);
    EXPECT_NEAR(p.widthLeft(s) + p.widthRight(s), 4.0, 1e-6);
  }
  // s = 0 at the first point, heading +x there; n > 0 is to the left (inside the circle).
  EXPECT_LT(p.position(0.0).norm(), 2e-3);
  EXPECT_NEAR(p.heading(0.0), 0.0, 1e-3);
  const FrenetPose inside = p.project(0.0, 1.0);
  EXPECT_NEAR(inside.n_m, 1.0, 2e-3);
  EXPECT_NEAR(p.deltaS(0.0, inside.s_m), 0.0, 1e-3);
}

TEST(ReferencePath, FormatIsChosenByContentNotName) {
  test::TempDir dir;
  std::ifstream in(testing::bundledTrack("circle_r15.csv"));
  std::stringstream text;
  text << in.rdbuf();
  const ReferencePath p = loadTrack(dir.write("circle.yaml", text.str()));
  EXPECT_EQ(p.name(), "circle");
  EXPECT_NEAR(p.length() / (kTwoPi * 15.0), 1.0, 1e-4);
}

TEST(ReferencePath, AnalyticCirclesFromRawSamples) {
  for (double r : {10.0, 15.0, 50.0}) {
    std::vector<Eigen::Vector2d> c;
    const int n = static_cast<int>(std::round(kTwoPi * r / 1.3));
    for (int i = 0; i < n; ++i) {
      const double a = kTwoPi * (i + 0.25 * std::sin(3.0 * i)) / n;  // irregular spacing
      c.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    const ReferencePath p =
        makeReferencePath(c, std::vector<double>(n, 1.5), std::vector<double>(n, 1.5), "circle");
    EXPECT_NEAR(p.length() / (kTwoPi * r), 1.0, 3e-4) << "R = " << r;  // smoothing bias 2.6e-4 at 10 m
    for (double s = 0.0; s < p.length(); s += 0.1)
      ASSERT_NEAR(p.curvature(s) * r, 1.0, 0.005) << "R = " << r << " s = " << s;
  }
}

TEST(ReferencePath, ParameterIsArcLength) {
  const ReferencePath p = loadTrack(testing::bundledTrack("fsg2019_cones.yaml"));
  // Measured arc length (chords of 1 mm: relative error ~1e-8) at every knot equals s to
  // 1e-6 of the lap; in between, the speed |dr/ds| of the cubic stays within 2e-4 of 1.
  const auto& k = p.knots();
  double measured = 0.0, s = 0.0, worst_knot = 0.0, worst_speed = 0.0;
  Eigen::Vector2d prev = p.position(0.0);
  for (std::size_t i = 1; i <= k.size(); ++i) {
    const double next = i < k.size() ? k[i] : p.length();
    const int steps = static_cast<int>(std::ceil((next - s) / 1e-3));
    const double h = (next - s) / steps;
    for (int j = 1; j <= steps; ++j) {
      const Eigen::Vector2d q = p.position(s + j * h);
      worst_speed = std::max(worst_speed, std::abs((q - prev).norm() / h - 1.0));
      measured += (q - prev).norm();
      prev = q;
    }
    s = next;
    worst_knot = std::max(worst_knot, std::abs(measured - s));
  }
  EXPECT_LT(worst_knot, 1e-6 * p.length());
  EXPECT_LT(worst_speed, 2e-4);
  // Knots about resample_spacing_m apart, from s = 0.
  EXPECT_DOUBLE_EQ(k.front(), 0.0);
  for (std::size_t i = 0; i + 1 < k.size(); ++i) {
    EXPECT_GT(k[i + 1] - k[i], 0.45);
    EXPECT_LT(k[i + 1] - k[i], 0.55);
  }
}

TEST(ReferencePath, HeadingCurvatureAndDerivativeAreConsistent) {
  const ReferencePath p = loadTrack(testing::bundledTrack("default_circuit.csv"));
  const double h = 1e-4;
  const auto& knots = p.knots();
  for (double s = 0.3; s < p.length(); s += 0.977) {
    // dpsi/ds = kappa |dr/ds|, and |dr/ds| is 1 to ~1e-4.
    const double dpsi = core::wrapAngle(p.heading(s + h) - p.heading(s - h)) / (2.0 * h);
    EXPECT_NEAR(dpsi, p.curvature(s), 1e-4 * std::abs(p.curvature(s)) + 1e-7) << "s = " << s;
    const Eigen::Vector2d t = (p.position(s + h) - p.position(s - h)) / (2.0 * h);
    EXPECT_NEAR(std::atan2(t.y(), t.x()), p.heading(s), 1e-6);
    // dkappa/ds jumps at knots (cubic pieces): compare only away from them.
    const auto it = std::lower_bound(knots.begin(), knots.end(), s);
    const double gap = std::min(it == knots.end() ? INFINITY : *it - s,
                                it == knots.begin() ? INFINITY : s - *(it - 1));
    if (gap < 2.0 * h) continue;
    const double dk = (p.curvature(s + h) - p.curvature(s - h)) / (2.0 * h);
    EXPECT_NEAR(dk, p.curvatureDerivative(s), 1e-6) << "s = " << s;
  }
}

TEST(ReferencePath, WrapAndDeltaS) {
  const ReferencePath p = loadTrack(testing::bundledTrack("circle_r15.csv"));
  const double L = p.length();
  EXPECT_NEAR(p.wrap(L + 1.0), 1.0, 1e-9);
  EXPECT_NEAR(p.wrap(-1.0), L - 1.0, 1e-9);
  EXPECT_NEAR(p.deltaS(L - 1.0, 1.0), 2.0, 1e-9);   // forward across the start line
  EXPECT_NEAR(p.deltaS(1.0, L - 1.0), -2.0, 1e-9);  // backward across it
  EXPECT_NEAR(p.deltaS(10.0, 20.0), 10.0, 1e-9);
  EXPECT_NEAR(p.position(3.0 + 5.0 * L).x(), p.position(3.0).x(), 1e-9);
}

TEST(ReferencePath, SafetyMarginNarrowsBothSides) {
  TrackOptions o;
  o.safety_margin_m = 0.75;
  const ReferencePath p = loadTrack(testing::bundledTrack("circle_r15.csv"), o);
  for (double s = 0.0; s < p.length(); s += 1.0) {
    EXPECT_NEAR(p.widthLeft(s), 1.25, 1e-3);
    EXPECT_NEAR(p.widthRight(s), 1.25, 1e-3);
  }
}

// Below the rules' 3 m the margin gives way, leaving the room of a 3 m track, never below half
// the margin; wider tracks keep it whole. Each stretch where it gave way is said.
TEST(ReferencePath, SafetyMarginGivesWayWhereTheTrackIsNarrowerThanTheRules) {
  auto circle = [](double half_width_m) {
    std::vector<Eigen::Vector2d> c;
    for (int i = 0; i < 72; ++i) c.emplace_back(15.0 * std::cos(kTwoPi * i / 72), 15.0 * std::sin(kTwoPi * i / 72));
    TrackOptions o;
    o.safety_margin_m = 0.6;
    return makeReferencePath(c, std::vector<double>(72, half_width_m), std::vector<double>(72, half_width_m), "c", o);
  };
  struct Case {
    double track_m, lane_m;
  };
  for (const Case k : {Case{3.2, 2.0}, Case{3.0, 1.8}, Case{2.8, 1.8}, Case{2.6, 1.8}, Case{2.0, 1.4}}) {
    const ReferencePath p = circle(0.5 * k.track_m);
    for (double s = 0.0; s < p.length(); s += 1.0) {
      ASSERT_NEAR(p.widthLeft(s) + p.widthRight(s), k.lane_m, 1e-3) << k.track_m << " m, s = " << s;
      // the real edges: the widths and the margin in effect
      ASSERT_NEAR(p.widthLeft(s) + p.marginAt(s), 0.5 * k.track_m, 1e-3) << k.track_m << " m, s = " << s;
    }
    const bool gave_way = k.track_m < 3.0;
    ASSERT_EQ(p.notes().size(), gave_way ? 1u : 0u) << k.track_m << " m";
    if (gave_way) {
      EXPECT_NE(p.notes().front().find("the safety margin gives way"), std::string::npos) << p.notes().front();
    }
  }
  // narrower than the rules along part of a lap: said once, where it is narrowest
  std::vector<Eigen::Vector2d> c;
  std::vector<double> w;
  for (int i = 0; i < 72; ++i) {
    c.emplace_back(15.0 * std::cos(kTwoPi * i / 72), 15.0 * std::sin(kTwoPi * i / 72));
    w.push_back(i >= 20 && i < 30 ? 1.35 + 0.01 * std::abs(i - 25) : 2.0);
  }
  TrackOptions o;
  o.safety_margin_m = 0.6;
  const ReferencePath p = makeReferencePath(c, w, w, "c", o);
  ASSERT_EQ(p.notes().size(), 1u);
  EXPECT_NE(p.notes().front().find("2.70 m wide"), std::string::npos) << p.notes().front();
  // the real edges as the file has them: 2 m each side, 1.35 m at the narrowest (smoothed as
  // the widths are, which rings by a few centimetres at the steps; s = 32.7 m)
  for (double s = 0.0; s < p.length(); s += 0.5) EXPECT_LT(p.widthLeft(s) + p.marginAt(s), 2.0 + 0.03) << "s = " << s;
  const double narrowest_s = kTwoPi * 15.0 * 25.0 / 72.0;
  EXPECT_LT(p.widthLeft(narrowest_s) + p.marginAt(narrowest_s), 1.5);
  EXPECT_NE(p.notes().front().find("gives way to 0.45 m"), std::string::npos) << p.notes().front();
  o.narrow_track_width_m = 0.0;  // the margin held everywhere
  EXPECT_TRUE(makeReferencePath(c, w, w, "c", o).notes().empty());
}

TEST(ReferencePath, ToCartesianOffsetsAlongTheLeftNormal) {
  const ReferencePath p = loadTrack(testing::bundledTrack("default_circuit.csv"));
  for (double s = 0.0; s < p.length(); s += 7.3) {
    const double psi = p.heading(s);
    const Eigen::Vector2d left(-std::sin(psi), std::cos(psi));
    EXPECT_NEAR((p.toCartesian(s, 1.2) - p.position(s) - 1.2 * left).norm(), 0.0, 1e-9);
  }
}

TEST(ReferencePath, WriterRoundTrip) {
  test::TempDir dir;
  const ReferencePath a = loadTrack(testing::bundledTrack("fss2019_cones.csv"));
  const std::string out = dir.path("fss2019_written.csv");
  writeCentreLineCsv(out, a, 1.0);
  TrackOptions exact;
  exact.smoothing = 0.0;  // an already smooth line needs none (smoothing again would tighten hairpins)
  const ReferencePath b = loadTrack(out, exact);
  EXPECT_EQ(b.name(), "fss2019_written");
  EXPECT_NEAR(b.length() / a.length(), 1.0, 1e-4);
  for (double s = 0.0; s < a.length(); s += 2.0) {
    const FrenetPose f = b.project(a.position(s).x(), a.position(s).y());
    EXPECT_LT(std::abs(f.n_m), 0.01);
    EXPECT_NEAR(b.widthLeft(f.s_m), a.widthLeft(s), 0.01);
    EXPECT_NEAR(b.widthRight(f.s_m), a.widthRight(s), 0.01);
  }
}

}  // namespace
}  // namespace codrive::track
