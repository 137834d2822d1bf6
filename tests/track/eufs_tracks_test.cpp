// The EUFS simulator's cone CSVs as it ships them: every bundled file reads with its cones and
// start pose, the closed ones build at the stack's margin, the event layouts that are no lap are
// refused, and each new kind of bad row is an error naming its line.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "core/error.hpp"
#include "track/cone_map.hpp"
#include "track/inner_width_clip.hpp"
#include "track/reference_path.hpp"
#include "track/track_file_info.hpp"
#include "track_test_support.hpp"

namespace codrive::track {
namespace {

using core::kTwoPi;

struct EufsFile {
  const char* file;
  std::size_t left, right, big_orange;
  const char* skipped;  ///< describeSkipped
  int start_line;       ///< car_start's line, 0 when the file has none
  double start_x, start_y, start_heading_rad;
  double length_m;  ///< the lap as the file has it (no margin), 0 for a layout that is no lap
  bool clockwise;
};

void PrintTo(const EufsFile& f, std::ostream* os) { *os << f.file; }

const EufsFile kFiles[] = {
    {"eufs_bm_long_straight.csv", 65, 68, 4, "", 139, 0.0, 0.0, 0.0, 299.7, false},
    {"eufs_bm_text_bubble.csv", 64, 68, 4, "", 138, 0.0, 0.0, 0.0, 299.2, false},
    {"eufs_b_shape_02_03_2023.csv", 40, 33, 4, "", 79, 0.0, 0.0, 0.0, 123.0, true},
    {"eufs_fsds_training.csv", 96, 96, 4, "", 198, 0.0, 0.0, 0.0, 383.5, false},
    {"eufs_hairpin_02_03_2023.csv", 21, 10, 4, "", 37, 0.0, 0.0, 0.0, 52.5, true},
    {"eufs_jellybean_02_03_2023.csv", 26, 17, 5, "", 50, 0.0, 0.0, 0.0, 63.4, true},
    {"eufs_qr_nov_2022.csv", 35, 34, 4, "", 75, 0.0, 0.0, 0.0, 127.4, false},
    {"eufs_smallcircle.csv", 15, 26, 4, "", 47, 0.0, 0.0, 0.0, 19.4, false},
    {"eufs_peanut.csv", 54, 64, 4, "", 124, 0.0, 0.0, 0.0, 103.4, false},
    {"eufs_small_oval.csv", 27, 30, 4, "", 63, 0.0, 0.0, 0.0, 99.7, false},
    {"eufs_small_track.csv", 35, 38, 4, "", 79, 0.0, 0.0, 0.0, 149.6, false},
    {"eufs_small_track_2.csv", 34, 39, 4, "", 79, 0.0, 0.0, 0.0, 150.1, false},
    {"eufs_track_created.csv", 77, 77, 0, "", 0, 0.0, 0.0, 0.0, 263.9, true},
    {"eufs_legacy_small_track.csv", 38, 31, 0, "", 0, 0.0, 0.0, 0.0, 103.0, true},
    {"eufs_acceleration.csv", 14, 14, 6, "12 small-orange (no side)", 48, -53.0, 0.0, 0.0, 0.0, false},
    {"eufs_skidpad.csv", 30, 30, 4, "30 midpoint, 20 small-orange (no side)", 116, 0.0, -14.4, 1.57079632679, 0.0,
     false},
};

TrackOptions stackMargin() {
  TrackOptions o;
  o.safety_margin_m = kStackTrackMargin_m;
  return o;
}

class EufsTrack : public ::testing::TestWithParam<EufsFile> {};

TEST_P(EufsTrack, ReadsWithItsConesAndStartPose) {
  const EufsFile& f = GetParam();
  const std::string path = testing::bundledTrack(f.file);
  const TrackFileInfo info = inspectTrackFile(path);
  EXPECT_EQ(info.format, TrackFormat::kConeCsv);
  EXPECT_EQ(describeSkipped(info.skipped_cones), f.skipped);
  const ConeMap map = readConeCsv(readTextFile(path));
  EXPECT_EQ(map.left.size(), f.left);
  EXPECT_EQ(map.right.size(), f.right);
  EXPECT_EQ(map.big_orange.size(), f.big_orange);
  if (f.start_line == 0) {
    EXPECT_FALSE(map.car_start);
  } else {
    ASSERT_TRUE(map.car_start);
    EXPECT_EQ(map.car_start->line, f.start_line);
    EXPECT_DOUBLE_EQ(map.car_start->position.x(), f.start_x);
    EXPECT_DOUBLE_EQ(map.car_start->position.y(), f.start_y);
    EXPECT_DOUBLE_EQ(map.car_start->heading_rad, f.start_heading_rad);
  }
  // the current files give every cone a diagonal covariance; the legacy one gives none
  const bool legacy = std::string(f.file).find("legacy") != std::string::npos;
  for (const auto* side : {&map.left, &map.right, &map.big_orange})
    for (const Cone& c : *side) {
      ASSERT_EQ(c.covariance_m2.has_value(), !legacy) << "line " << c.line;
      if (legacy) continue;
      EXPECT_GT((*c.covariance_m2)(0, 0), 0.0) << "line " << c.line;
      EXPECT_EQ((*c.covariance_m2)(0, 0), (*c.covariance_m2)(1, 1)) << "line " << c.line;
      EXPECT_EQ((*c.covariance_m2)(0, 1), 0.0) << "line " << c.line;
    }
}

TEST_P(EufsTrack, ClosedOnesBuildAtTheStackMarginOpenOnesAreRefused) {
  const EufsFile& f = GetParam();
  const std::string path = testing::bundledTrack(f.file);
  if (f.length_m == 0.0) {  // acceleration: a straight; skidpad: a figure of eight
    for (const TrackOptions& o : {TrackOptions{}, stackMargin()}) {
      try {
        loadTrack(path, o);
        ADD_FAILURE() << f.file << " accepted as a lap";
      } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        const std::string& m = e.message();
        EXPECT_TRUE(m.find("simple loop") != std::string::npos || m.find("cross") != std::string::npos)
            << e.what();
      }
    }
    return;
  }
  const ReferencePath as_is = loadTrack(path);
  EXPECT_NEAR(as_is.length(), f.length_m, 0.1);
  EXPECT_EQ(as_is.clockwise(), f.clockwise);
  if (std::string(f.file) == "eufs_track_created.csv") {
    // 0.5 m between its blue and yellow cones: narrower than the stack's margins, even where
    // they give way to half
    try {
      loadTrack(path, stackMargin());
      ADD_FAILURE() << "a track 0.5 m wide accepted at the stack's margin";
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find("width minus the safety margin of 0.3 m is not positive"), std::string::npos) << e.what();
    }
    return;
  }
  const ReferencePath p = loadTrack(path, stackMargin());
  EXPECT_NEAR(p.length(), as_is.length(), 1e-9);
  // s = 0 between the big orange cones: within a few metres of the car_start, the car heading
  // the way the track runs there
  if (f.big_orange > 0) {
    const ConeMap map = readConeCsv(readTextFile(path));
    Eigen::Vector2d gate = Eigen::Vector2d::Zero();
    for (const Cone& c : map.big_orange) gate += c.position / static_cast<double>(map.big_orange.size());
    EXPECT_LT((p.position(0.0) - gate).norm(), 1.0) << f.file;
    const FrenetPose car = p.project(f.start_x, f.start_y, f.start_heading_rad);
    EXPECT_LT(std::abs(car.mu_rad), 0.5) << f.file;
  }
  for (double s = 0.0; s < p.length(); s += 0.05) {
    ASSERT_GT(p.widthLeft(s), 0.0) << f.file << " s = " << s;
    ASSERT_GT(p.widthRight(s), 0.0) << f.file << " s = " << s;
    const double inner = p.curvature(s) > 0.0 ? p.widthLeft(s) : p.widthRight(s);
    ASSERT_LT(inner * std::abs(p.curvature(s)), 1.0) << f.file << " s = " << s;
  }
  // what building it changed: the hairpin's inner widths clipped; on the narrow ones (the
  // simulator's tracks are narrower than the rules' 3 m) the margin giving way
  const bool hairpin = std::string(f.file) == "eufs_hairpin_02_03_2023.csv";
  bool clipped = false;
  for (const std::string& note : p.notes()) {
    const bool clip = note.rfind("right width clipped from ", 0) == 0;
    clipped = clipped || clip;
    EXPECT_TRUE(clip || note.find("the safety margin gives way") != std::string::npos) << f.file << ": " << note;
  }
  EXPECT_EQ(clipped, hairpin) << f.file;
}

INSTANTIATE_TEST_SUITE_P(Bundled, EufsTrack, ::testing::ValuesIn(kFiles));

TEST(EufsHairpin, InnerWidthsAreClippedToTheRadiusOfCurvatureAndSaidWhere) {
  for (const TrackOptions& o : {TrackOptions{}, stackMargin()}) {
    const ReferencePath p = loadTrack(testing::bundledTrack("eufs_hairpin_02_03_2023.csv"), o);
    std::vector<std::string> clips;
    for (const std::string& note : p.notes())
      if (note.find("the safety margin gives way") == std::string::npos) clips.push_back(note);
    ASSERT_FALSE(clips.empty());
    for (const std::string& note : clips) {
      EXPECT_EQ(note.rfind("right width clipped from ", 0), 0u) << note;
      EXPECT_NE(note.find(" m at s = "), std::string::npos) << note;
      EXPECT_NE(note.find("the radius of curvature there is"), std::string::npos) << note;
    }
    // the tightest bend of the smoothed centre line, at the east end of the island (s = 13 m)
    EXPECT_NE(clips.front().find("at s = 13.0 m"), std::string::npos) << clips.front();
    // the clipped width keeps to the allowed share of the radius, between the grid points too;
    // elsewhere the widths are as they were, below the radius
    double worst = 0.0, worst_clipped = 0.0;
    for (double s = 0.0; s < p.length(); s += 0.01) {
      if (p.curvature(s) >= 0.0) continue;
      const double share = -p.widthRight(s) * p.curvature(s);
      worst = std::max(worst, share);
      if (s > 11.0 && s < 15.0) worst_clipped = std::max(worst_clipped, share);
    }
    EXPECT_LT(worst, 1.0);
    EXPECT_LT(worst_clipped, kMaxInnerWidthShare + 0.02);
    EXPECT_GT(worst_clipped, kMaxInnerWidthShare - 0.02);
  }
}

TEST(InnerWidthClip, ClipsTheStretchAboveTheShareAroundAViolation) {
  WidthProfile p;
  p.length_m = 100.0;
  for (int j = 0; j < 400; ++j) {
    const double s = 0.25 * j;
    p.s_m.push_back(s);
    p.kappa_radpm.push_back(-0.4 * std::exp(-0.5 * std::pow((s - 50.0) / 2.0, 2)));  // a right-hand bend
    p.left_m.push_back(2.0);
    p.right_m.push_back(3.0);
  }
  const WidthProfile before = p;
  const std::vector<InnerWidthClip> clips = clipInnerWidths(p);
  ASSERT_EQ(clips.size(), 1u);
  EXPECT_FALSE(clips[0].left);
  EXPECT_EQ(clips[0].worst, 200u);
  EXPECT_DOUBLE_EQ(clips[0].width_m, 3.0);
  EXPECT_DOUBLE_EQ(clips[0].radius_m, 2.5);
  EXPECT_DOUBLE_EQ(clips[0].clipped_m, kMaxInnerWidthShare * 2.5);
  EXPECT_GT(clips[0].violating_m, 0.0);
  EXPECT_EQ(p.left_m, before.left_m) << "the outer side is not touched";
  for (std::size_t j = 0; j < p.s_m.size(); ++j) {
    const double share = before.right_m[j] * -before.kappa_radpm[j];
    EXPECT_LE(p.right_m[j] * -p.kappa_radpm[j], kMaxInnerWidthShare + 1e-12) << j;
    if (share <= kMaxInnerWidthShare) {
      EXPECT_EQ(p.right_m[j], before.right_m[j]) << j;
    }
  }
  // nothing reaching the radius: nothing clipped, also where the width takes more than the share
  WidthProfile fine = before;
  for (double& w : fine.right_m) w = 2.4;  // 0.96 of the tightest radius
  EXPECT_TRUE(clipInnerWidths(fine).empty());
  EXPECT_EQ(fine.right_m, std::vector<double>(400, 2.4));
}

// ---- the cone CSV's EUFS rows and columns ----

constexpr const char* kHeader = "tag,x,y,direction,x_variance,y_variance,xy_covariance\n";

/// A counter-clockwise ring of blue (inside, r 18 m) and yellow (outside, r 22 m) cones in the
/// EUFS layout, blue on lines 2-37, yellow on 38-73; `extra` appended from line 74.
std::string eufsRing(const std::string& extra = "", const std::string& header = kHeader) {
  std::ostringstream o;
  o.precision(12);
  o << header;
  for (const double r : {18.0, 22.0})
    for (int i = 0; i < 36; ++i)
      o << (r < 20.0 ? "blue," : "yellow,") << r * std::cos(kTwoPi * i / 36) << ',' << r * std::sin(kTwoPi * i / 36)
        << ",0.0,0.01,0.01,0.0\n";
  return o.str() + extra;
}

TEST(EufsRows, CarStartIsTheStartWithoutBigOrangeCones) {
  test::TempDir dir;
  const std::string path = dir.write("ring.csv", eufsRing("car_start,0.0,20.0,3.14159265,0.0,0.0,0.0\n"));
  const ConeMap map = readConeCsv(readTextFile(path));
  ASSERT_TRUE(map.car_start);
  EXPECT_EQ(map.car_start->line, 74);
  EXPECT_NEAR(map.car_start->heading_rad, 3.14159265, 1e-12);
  const ReferencePath p = loadTrack(path);
  EXPECT_FALSE(p.clockwise());
  EXPECT_LT((p.position(0.0) - Eigen::Vector2d(0.0, 20.0)).norm(), 0.1);
  EXPECT_TRUE(p.notes().empty());
  // big orange cones, where there are any, mark the start all the same
  const std::string gate = dir.write("gate.csv", eufsRing("big_orange,17.5,0.0,0,0,0,0\nbig_orange,22.5,0.0,0,0,0,0\n"
                                                          "car_start,0.0,20.0,3.14159265,0,0,0\n"));
  EXPECT_LT((loadTrack(gate).position(0.0) - Eigen::Vector2d(20.0, 0.0)).norm(), 0.2);
}

TEST(EufsRows, CarStartHeadingAgainstTheColoursIsRefused) {
  test::TempDir dir;
  // at (0, 20) the counter-clockwise ring runs towards -x; a car heading +x drives it clockwise
  testing::expectInputError(dir.write("against.csv", eufsRing("car_start,0.0,20.0,0.0,0,0,0\n")), 74,
                   "car_start heading 0 rad (0 deg) points against the driving direction blue-left implies");
  // 80 degrees off is a car not yet lined up, no contradiction
  EXPECT_NO_THROW(loadTrack(dir.write("askew.csv", eufsRing("car_start,0.0,20.0,1.745,0,0,0\n"))));
}

TEST(EufsRows, BadCarStartRowsNameTheirLine) {
  test::TempDir dir;
  testing::expectInputError(dir.write("two.csv", eufsRing("car_start,0,20,3.1,0,0,0\ncar_start,0,20,3.1,0,0,0\n")), 75,
                   "a second car_start row (the first is on line 74)");
  testing::expectInputError(dir.write("nan.csv", eufsRing("car_start,0,20,nan,0,0,0\n")), 74,
                   "car_start direction is not finite: 'nan'");
  testing::expectInputError(dir.write("inf.csv", eufsRing("car_start,0,20,-inf,0,0,0\n")), 74, "not finite");
  testing::expectInputError(dir.write("word.csv", eufsRing("car_start,0,20,north,0,0,0\n")), 74,
                   "car_start direction is not a number: 'north'");
  testing::expectInputError(dir.write("nodir.csv", eufsRing("car_start,0,20\n", "tag,x,y\n")), 74,
                   "car_start without a heading: the header on line 1 has no direction column");
  // without a header the heading is column 4
  std::string headless = eufsRing("car_start,0,20,3.14159265,0,0,0\n");
  headless = headless.substr(headless.find('\n') + 1);
  const ConeMap map = readConeCsv(readTextFile(dir.write("headless.csv", headless)));
  ASSERT_TRUE(map.car_start);
  EXPECT_NEAR(map.car_start->heading_rad, 3.14159265, 1e-12);
  EXPECT_EQ(map.car_start->line, 73);
  EXPECT_FALSE(map.left.front().covariance_m2) << "variances are read by the header's names only";
}

TEST(EufsRows, CovarianceColumnsByTheHeadersNames) {
  test::TempDir dir;
  // the columns in another order
  const std::string path = dir.write("order.csv", "tag,xy_covariance,x,y_variance,y,x_variance\n"
                                                  "blue,0.02,1.0,0.09,2.0,0.04\n");
  const ConeMap map = readConeCsv(readTextFile(path));
  ASSERT_EQ(map.left.size(), 1u);
  EXPECT_EQ(map.left[0].position, Eigen::Vector2d(1.0, 2.0)) << "x and y by their names too";
  ASSERT_TRUE(map.left[0].covariance_m2);
  const Eigen::Matrix2d& c = *map.left[0].covariance_m2;
  EXPECT_DOUBLE_EQ(c(0, 0), 0.04);
  EXPECT_DOUBLE_EQ(c(1, 1), 0.09);
  EXPECT_DOUBLE_EQ(c(0, 1), 0.02);
  EXPECT_DOUBLE_EQ(c(1, 0), 0.02);
  // a perfect correlation is a (singular) covariance
  EXPECT_NO_THROW(readConeCsv(readTextFile(dir.write("singular.csv", std::string(kHeader) + "blue,1,2,0,0.1,0.1,0.1\n"))));
}

TEST(EufsRows, BadVariancesNameLineAndColumn) {
  test::TempDir dir;
  const std::string ring = eufsRing();
  auto withRow = [&](const std::string& name, const std::string& row) {  // replaces line 5 (a blue cone)
    std::istringstream in(ring);
    std::ostringstream out;
    int k = 0;
    for (std::string l; std::getline(in, l);) out << (++k == 5 ? row : l) << '\n';
    return dir.write(name, out.str());
  };
  testing::expectInputError(withRow("negative.csv", "blue,15.5,9.0,0,-0.01,0.01,0"), 5,
                   "x_variance = -0.01 is negative");
  testing::expectInputError(withRow("negative_y.csv", "blue,15.5,9.0,0,0.01,-1e-3,0"), 5, "y_variance = -1e-3 is negative");
  testing::expectInputError(withRow("nan.csv", "blue,15.5,9.0,0,0.01,nan,0"), 5, "y_variance is not finite: 'nan'");
  testing::expectInputError(withRow("inf.csv", "blue,15.5,9.0,0,0.01,0.01,inf"), 5, "xy_covariance is not finite: 'inf'");
  testing::expectInputError(withRow("empty.csv", "blue,15.5,9.0,0,,0.01,0"), 5, "empty x_variance cell");
  testing::expectInputError(withRow("psd.csv", "blue,15.5,9.0,0,0.01,0.01,0.02"), 5,
                   "xy_covariance^2 > x_variance * y_variance (not positive semidefinite)");
  // the car_start row's too
  testing::expectInputError(dir.write("start.csv", eufsRing("car_start,0,20,3.1,-1,0,0\n")), 74, "x_variance = -1 is negative");
}

TEST(EufsRows, RepeatedHeaderIsSkippedADifferentOneIsAnError) {
  test::TempDir dir;
  // as the EUFS track editor writes it: the header again before the yellow cones
  std::string ring = eufsRing();
  const std::size_t yellow = ring.find("yellow");
  std::string repeated = ring;
  repeated.insert(yellow, "\"tag\",X,y, direction ,x_variance,y_variance,xy_covariance\r\n");
  const ConeMap map = readConeCsv(readTextFile(dir.write("repeated.csv", repeated)));
  EXPECT_EQ(map.left.size(), 36u);
  EXPECT_EQ(map.right.size(), 36u);
  EXPECT_NO_THROW(loadTrack(dir.path("repeated.csv")));
  std::string other = ring;
  other.insert(yellow, "tag,x,y\n");
  testing::expectInputError(dir.write("other.csv", other), 38,
                   "header 'tag,x,y' in mid-file differs from the one on line 1 "
                   "('tag,x,y,direction,x_variance,y_variance,xy_covariance')");
  const std::string headless = ring.substr(ring.find('\n') + 1);
  testing::expectInputError(dir.write("late.csv", headless + "tag,x,y\n"), 73, "in mid-file (the file starts without one)");
}

TEST(EufsRows, MidpointsAreCountedAndBoundNothing) {
  test::TempDir dir;
  const std::string path = dir.write("mid.csv", eufsRing("midpoint,20,0,0,0,0,0\nmidpoint,0,20,0,0,0,0\n"));
  const TrackFileInfo info = inspectTrackFile(path);
  EXPECT_EQ(describeSkipped(info.skipped_cones), "2 midpoint");
  EXPECT_EQ(skippedConesNote(info), path + ": skipped 2 midpoint (they mark no boundary)");
  EXPECT_NO_THROW(loadTrack(path));
  // a file may start with these rows: still a cone CSV
  const std::string first = dir.write("first.csv", "car_start,0,20,3.1\n" + eufsRing().substr(std::string(kHeader).size()));
  EXPECT_EQ(inspectTrackFile(first).format, TrackFormat::kConeCsv);
  EXPECT_EQ(parseConeCsvMarker("CAR-START"), ConeCsvMarker::kCarStart);
  EXPECT_EQ(parseConeCsvMarker("midpoint"), ConeCsvMarker::kMidpoint);
  EXPECT_FALSE(parseConeCsvMarker("car"));
  EXPECT_FALSE(parseConeClass("car_start")) << "not a cone";
}

TEST(EufsRows, LegacyTagsAreTheOlderNamesOfTheSides) {
  EXPECT_EQ(parseConeClass("left"), ConeClass::kBlue);
  EXPECT_EQ(parseConeClass("Right"), ConeClass::kYellow);
  EXPECT_EQ(parseConeClass("big"), ConeClass::kBigOrange);
  test::TempDir dir;
  std::ostringstream o;
  o << "tag,x,y\n";
  for (int i = 0; i < 36; ++i) o << "left," << 18 * std::cos(kTwoPi * i / 36) << ',' << 18 * std::sin(kTwoPi * i / 36) << '\n';
  for (int i = 0; i < 36; ++i) o << "right," << 22 * std::cos(kTwoPi * i / 36) << ',' << 22 * std::sin(kTwoPi * i / 36) << '\n';
  o << "big,17.5,-0.5\nbig,22.5,-0.5\n";
  const ConeMap map = readConeCsv(readTextFile(dir.write("legacy.csv", o.str())));
  EXPECT_EQ(map.left.size(), 36u);
  EXPECT_EQ(map.right.size(), 36u);
  EXPECT_EQ(map.big_orange.size(), 2u);
  const ReferencePath p = loadTrack(dir.path("legacy.csv"));
  EXPECT_FALSE(p.clockwise()) << "left (blue) inside: counter-clockwise";
  EXPECT_LT((p.position(0.0) - Eigen::Vector2d(20.0, -0.5)).norm(), 0.2);
}

}  // namespace
}  // namespace codrive::track
