// Every cone class the simulators write is read: side lists decide the side where the colour
// does not, start cones stay in their side list, cones that bound nothing are skipped and
// counted; unknown names and open layouts are errors naming file and line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/angles.hpp"
#include "core/error.hpp"
#include "track/cone_map.hpp"
#include "track/reference_path.hpp"
#include "track/track_file_info.hpp"
#include "track_test_support.hpp"

namespace codrive::track {
namespace {

using core::kTwoPi;

constexpr int kCones = 36;        // per side
constexpr double kInner_m = 18.0;  // counter-clockwise ring: the left boundary is inside
constexpr double kOuter_m = 22.0;

Eigen::Vector2d onCircle(double r, int i) {
  const double a = kTwoPi * i / kCones;
  return {r * std::cos(a), r * std::sin(a)};
}

std::string pacsimCone(const Eigen::Vector2d& p, const std::string& cls) {
  std::ostringstream o;
  o.precision(12);
  o << "  - position: [" << p.x() << ", " << p.y() << ", 0.0]\n    class: " << cls << "\n";
  return o.str();
}

/// A PacSim ring: cones 0 and 1 of the right side are big-orange (the start, as PacSim's FSG24
/// has them), cones 10-12 of each side small-orange / orange / unknown; extra entries are
/// appended to the lists.
std::string pacsimRing(const std::string& extra_left = "", const std::string& extra_right = "",
                       const std::string& time_keeping = "", const std::string& unknown = "") {
  std::ostringstream o;
  o << "track:\n  version: 1.0\n  lanesFirstWithLastConnected: true\n"
    << "  start:\n    position: [0.0, 0.0, 0.0]\n    orientation: [0.0, 0.0, 0.0]\n  left:\n";
  const char* mid[] = {"small-orange", "orange", "unknown"};
  for (int i = 0; i < kCones; ++i)
    o << pacsimCone(onCircle(kInner_m, i), i >= 10 && i <= 12 ? mid[i - 10] : "blue");
  o << extra_left << "  right:\n";
  for (int i = 0; i < kCones; ++i)
    o << pacsimCone(onCircle(kOuter_m, i),
                    i <= 1 ? "big-orange" : (i >= 10 && i <= 12 ? mid[i - 10] : "yellow"));
  o << extra_right << "  time_keeping:" << (time_keeping.empty() ? " []\n" : "\n" + time_keeping)
    << "  unknown:" << (unknown.empty() ? " []\n" : "\n" + unknown);
  return o.str();
}

ConeMap readYaml(const test::TempDir& dir, const std::string& name, const std::string& text) {
  return readConeYaml(readTextFile(dir.write(name, text)));
}

ConeMap readCsv(const test::TempDir& dir, const std::string& name, const std::string& text) {
  return readConeCsv(readTextFile(dir.write(name, text)));
}

/// 1-based line of the first occurrence of `needle`.
int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  return at == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

TEST(ConeClass, NamesAsTheSimulatorsSpellThem) {
  EXPECT_EQ(parseConeClass("big-orange"), ConeClass::kBigOrange);
  EXPECT_EQ(parseConeClass("big_orange"), ConeClass::kBigOrange);
  EXPECT_EQ(parseConeClass("Big_Orange"), ConeClass::kBigOrange);
  EXPECT_EQ(parseConeClass("small-orange"), ConeClass::kSmallOrange);
  EXPECT_EQ(parseConeClass("orange"), ConeClass::kSmallOrange);
  EXPECT_EQ(parseConeClass("timekeeping"), ConeClass::kTimekeeping);
  EXPECT_EQ(parseConeClass("invisible"), ConeClass::kInvisible);
  EXPECT_EQ(parseConeClass("unknown"), ConeClass::kUnknown);
  EXPECT_EQ(parseConeClass("\"blue\""), ConeClass::kBlue);
  EXPECT_FALSE(parseConeClass("purple"));
  EXPECT_FALSE(parseConeClass(""));
  EXPECT_EQ(describeSkipped({{"timekeeping", 2}, {"invisible", 1}}), "1 invisible, 2 timekeeping");
  EXPECT_EQ(describeSkipped({}), "");
}

TEST(PacsimCones, StartAndOrangeConesOfASideListBoundThatSide) {
  test::TempDir dir;
  const ConeMap map = readYaml(dir, "ring.yaml", pacsimRing());
  EXPECT_EQ(map.left.size(), static_cast<std::size_t>(kCones));
  EXPECT_EQ(map.right.size(), static_cast<std::size_t>(kCones));
  ASSERT_EQ(map.big_orange.size(), 2u);
  EXPECT_LT((map.big_orange[0].position - onCircle(kOuter_m, 0)).norm(), 1e-9);
  EXPECT_TRUE(map.skipped.empty()) << describeSkipped(map.skipped);
  // the side lists keep their order: the orange cones sit where they are in the loop
  EXPECT_LT((map.left[11].position - onCircle(kInner_m, 11)).norm(), 1e-9);
  EXPECT_LT((map.right[1].position - onCircle(kOuter_m, 1)).norm(), 1e-9);

  const ReferencePath p = loadTrack(dir.path("ring.yaml"));
  EXPECT_NEAR(p.length(), kTwoPi * 20.0, 0.5);
  EXPECT_FALSE(p.clockwise());
  for (double s = 0.0; s < p.length(); s += 2.0) {
    EXPECT_NEAR(p.position(s).norm(), 20.0, 0.1) << s;
    EXPECT_NEAR(p.widthLeft(s), 2.0, 0.1) << s;
    EXPECT_NEAR(p.widthRight(s), 2.0, 0.1) << s;
  }
  // s = 0 next to the big orange cones (outer cones 0 and 1)
  const double half = 0.5 * kTwoPi / kCones;
  EXPECT_LT((p.position(0.0) - 20.0 * Eigen::Vector2d(std::cos(half), std::sin(half))).norm(), 0.2);
}

TEST(PacsimCones, TheListDecidesTheSideAsPacsimDoes) {
  // PacSim's skidpad puts yellow cones in left:; the list is the lane
  test::TempDir dir;
  std::string text = pacsimRing();
  const std::string blue = "class: blue\n";
  text.replace(text.find(blue), blue.size(), "class: yellow\n");
  const ConeMap map = readYaml(dir, "swapped.yaml", text);
  EXPECT_EQ(map.left.size(), static_cast<std::size_t>(kCones));
  EXPECT_LT((map.left[0].position - onCircle(kInner_m, 0)).norm(), 1e-9);
  EXPECT_NO_THROW(loadTrack(dir.path("swapped.yaml")));
}

TEST(PacsimCones, ConesThatMarkNoBoundaryAreSkippedAndCounted) {
  test::TempDir dir;
  const std::string gate = pacsimCone({0.0, 17.0}, "timekeeping") + pacsimCone({0.0, 23.0}, "timekeeping");
  const std::string invisible = pacsimCone({5.0, 5.0}, "invisible");  // far off the ring
  const std::string unknown = pacsimCone({60.0, 0.0}, "unknown") + pacsimCone({61.0, 0.0}, "unknown") +
                              pacsimCone({62.0, 0.0}, "blue") + pacsimCone({63.0, 0.0}, "small-orange") +
                              pacsimCone({20.0, -1.0}, "big-orange");
  const std::string path = dir.write("all.yaml", pacsimRing(invisible, pacsimCone({5.0, 6.0}, "timekeeping"), gate, unknown));
  const ConeMap map = readConeYaml(readTextFile(path));
  EXPECT_EQ(map.left.size(), static_cast<std::size_t>(kCones)) << "the invisible cone bounds nothing";
  EXPECT_EQ(map.right.size(), static_cast<std::size_t>(kCones)) << "the timekeeping cone bounds nothing";
  EXPECT_EQ(map.big_orange.size(), 3u) << "big orange cones of unknown: mark the start";
  EXPECT_EQ(map.skipped.at("timekeeping"), 3);
  EXPECT_EQ(map.skipped.at("invisible"), 1);
  EXPECT_EQ(map.skipped.at("unknown"), 2);
  EXPECT_EQ(map.skipped.at("blue (in unknown:)"), 1);
  EXPECT_EQ(map.skipped.at("small-orange (in unknown:)"), 1);
  EXPECT_EQ(map.skipped.size(), 5u);
  // the track is the ring all the same
  const ReferencePath p = loadTrack(path);
  for (double s = 0.0; s < p.length(); s += 2.0) EXPECT_NEAR(p.position(s).norm(), 20.0, 0.1) << s;
  // and the one line the command line prints says what was skipped
  const std::string note = skippedConesNote(inspectTrackFile(path));
  EXPECT_EQ(note, path + ": skipped 1 blue (in unknown:), 1 invisible, 1 small-orange (in unknown:), 3 timekeeping, "
                         "2 unknown (they mark no boundary)");
}

TEST(PacsimCones, BundledFilesLoadWithTheirGateCounted) {
  for (const char* name : {"fsg2019_cones.yaml", "fsg2023_cones.yaml", "fse2023_cones.yaml", "fss2019_cones.yaml"}) {
    const TrackFileInfo info = inspectTrackFile(testing::bundledTrack(name));
    EXPECT_EQ(info.format, TrackFormat::kConeYaml);
    EXPECT_EQ(describeSkipped(info.skipped_cones), "2 timekeeping") << name;
  }
  const TrackFileInfo centre = inspectTrackFile(testing::bundledTrack("fsg2019_centerline.csv"));
  EXPECT_EQ(std::string(trackKind(centre.format)), "centre line");
  EXPECT_EQ(skippedConesNote(centre), "");
}

TEST(PacsimCones, BadClassOpenLayoutAndBadEntriesNameFileAndLine) {
  test::TempDir dir;
  std::string text = pacsimRing();
  // line 9 is the first left cone's class
  const std::string blue = "class: blue\n";
  std::string purple = text;
  purple.replace(purple.find(blue), blue.size(), "class: purple\n");
  testing::expectInputError(dir.write("purple.yaml", purple), 9, "left: unknown cone class 'purple'");
  std::string open = text;
  const std::string closed = "lanesFirstWithLastConnected: true";
  open.replace(open.find(closed), closed.size(), "lanesFirstWithLastConnected: false");
  testing::expectInputError(dir.write("open.yaml", open), 3, "open layout");
  const std::string green = pacsimRing("", "", "  - position: [1, 2, 0]\n    class: green\n");
  testing::expectInputError(dir.write("tk.yaml", green), lineOf(green, "class: green"),
                   "time_keeping: unknown cone class 'green'");
  const std::string scalar = pacsimRing("", "", "", "    3\n");
  testing::expectInputError(dir.write("list.yaml", scalar), lineOf(scalar, "    3"), "unknown must be a list of cones");
  const std::string nameless = pacsimRing("  - class: blue\n");
  testing::expectInputError(dir.write("nameless.yaml", nameless), lineOf(nameless, "  - class: blue"), "left: cone without position");
}

TEST(FlatConeLists, CsvWithEveryClass) {
  test::TempDir dir;
  std::ostringstream o;
  o.precision(12);
  o << "tag,x,y\n";
  for (int i = 0; i < kCones; ++i) o << "blue," << onCircle(kInner_m, i).x() << ',' << onCircle(kInner_m, i).y() << '\n';
  for (int i = 0; i < kCones; ++i) o << "yellow," << onCircle(kOuter_m, i).x() << ',' << onCircle(kOuter_m, i).y() << '\n';
  o << "big-orange,20.5,-0.6\nBIG_ORANGE,20.5,0.6\nsmall-orange,40,0\norange,41,0\nunknown,42,0\n"
       "timekeeping,0,17\ninvisible,0,30\n";
  const ConeMap map = readCsv(dir, "flat.csv", o.str());
  EXPECT_EQ(map.left.size(), static_cast<std::size_t>(kCones));
  EXPECT_EQ(map.right.size(), static_cast<std::size_t>(kCones));
  EXPECT_EQ(map.big_orange.size(), 2u);
  EXPECT_EQ(describeSkipped(map.skipped), "1 invisible, 2 small-orange (no side), 1 timekeeping, 1 unknown (no side)");
  const ReferencePath p = loadTrack(dir.path("flat.csv"));
  EXPECT_LT((p.position(0.0) - Eigen::Vector2d(20.0, 0.0)).norm(), 0.1) << "start between the big orange cones";
  // the format is told by content: a file that starts with a PacSim class name is a cone CSV
  EXPECT_NO_THROW(loadTrack(dir.write("first.csv", "big-orange,20.5,-0.6\n" + o.str().substr(8))));
}

TEST(FlatConeLists, FssimOrangeAndTimekeepingListsAreCounted) {
  test::TempDir dir;
  std::ostringstream o;
  o << "cones_left:\n";
  for (int i = 0; i < kCones; ++i) o << "- [" << onCircle(kInner_m, i).x() << ", " << onCircle(kInner_m, i).y() << "]\n";
  o << "cones_right:\n";
  for (int i = 0; i < kCones; ++i) o << "- [" << onCircle(kOuter_m, i).x() << ", " << onCircle(kOuter_m, i).y() << "]\n";
  o << "cones_orange:\n- [40, 0]\ncones_orange_big:\n- [20.5, -0.6]\n- [20.5, 0.6]\ntk_device:\n- [0, 17]\n- [0, 23]\n";
  const ConeMap map = readYaml(dir, "fssim.yaml", o.str());
  EXPECT_EQ(map.big_orange.size(), 2u);
  EXPECT_EQ(describeSkipped(map.skipped), "1 small-orange (no side), 2 timekeeping");
  const TrackFileInfo bundled = inspectTrackFile(testing::bundledTrack("fsi_fssim_cones.yaml"));
  EXPECT_EQ(describeSkipped(bundled.skipped_cones), "2 timekeeping");
}

TEST(FlatConeLists, UnknownTagNamesFileAndLine) {
  test::TempDir dir;
  std::ostringstream o;
  o << "tag,x,y\n";
  for (int i = 0; i < kCones; ++i) o << "blue," << onCircle(kInner_m, i).x() << ',' << onCircle(kInner_m, i).y() << '\n';
  o << "green,1,2\n";
  testing::expectInputError(dir.write("green.csv", o.str()), kCones + 2, "unknown cone tag 'green'");
}

}  // namespace
}  // namespace codrive::track
