// Every kind of bad track input is an InputError naming the file and, where one line is at
// fault, that line.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/angles.hpp"
#include "core/error.hpp"
#include "track/reference_path.hpp"
#include "track_test_support.hpp"

namespace codrive::track {
namespace {

using core::kTwoPi;

/// Centre-line CSV of a circle (header on line 1, point k on line k + 2).
std::string circleCsv(double r, int n, double wl = 1.5, double wr = 1.5) {
  std::ostringstream o;
  o << "# x_m,y_m,w_tr_right_m,w_tr_left_m\n";
  for (int i = 0; i < n; ++i)
    o << r * std::cos(kTwoPi * i / n) << ',' << r * std::sin(kTwoPi * i / n) << ',' << wr << ','
      << wl << '\n';
  return o.str();
}

/// Replaces line `line` (1-based) of text.
std::string withLine(const std::string& text, int line, const std::string& replacement) {
  std::istringstream in(text);
  std::ostringstream out;
  int k = 0;
  for (std::string l; std::getline(in, l);) out << (++k == line ? replacement : l) << '\n';
  return out.str();
}

std::string coneCsv() {
  std::ostringstream o;
  o << "tag,x,y\n";
  for (int i = 0; i < 40; ++i) o << "blue," << 22 * std::cos(kTwoPi * i / 40) << ',' << 22 * std::sin(kTwoPi * i / 40) << '\n';
  for (int i = 0; i < 40; ++i) o << "yellow," << 18 * std::cos(kTwoPi * i / 40) << ',' << 18 * std::sin(kTwoPi * i / 40) << '\n';
  return o.str();
}

std::string coneYaml() {
  std::ostringstream o;
  o << "cones_left:\n";
  for (int i = 0; i < 30; ++i) o << "- [" << 22 * std::cos(kTwoPi * i / 30) << ", " << 22 * std::sin(kTwoPi * i / 30) << "]\n";
  o << "cones_right:\n";
  for (int i = 0; i < 30; ++i) o << "- [" << 18 * std::cos(kTwoPi * i / 30) << ", " << 18 * std::sin(kTwoPi * i / 30) << "]\n";
  return o.str();
}

class BadInput : public ::testing::Test {
 protected:
  /// Loads `content` from a temp file; expects an InputError at `line` whose message has `what`.
  void expectError(const std::string& content, int line, const std::string& what,
                   const std::string& name = "track.csv") {
    const std::string path = dir_.write(name, content);
    expectErrorAt(path, line, what);
  }
  void expectErrorAt(const std::string& path, int line, const std::string& what,
                     const TrackOptions& options = {}) {
    try {
      loadTrack(path, options);
      ADD_FAILURE() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
    }
  }
  test::TempDir dir_;
};

TEST_F(BadInput, SanityTheGoodFilesLoad) {
  EXPECT_NO_THROW(loadTrack(dir_.write("ok.csv", circleCsv(20.0, 60))));
  EXPECT_NO_THROW(loadTrack(dir_.write("ok_cones.csv", coneCsv())));
  EXPECT_NO_THROW(loadTrack(dir_.write("ok_cones.yaml", coneYaml())));
}

TEST_F(BadInput, MissingFileDirectoryEmptyBinary) {
  expectErrorAt(dir_.path("does_not_exist.csv"), 0, "not found");
  expectErrorAt(dir_.path(""), 0, "directory");
  expectError("", 0, "empty");
  expectError("  \n\n \t\n", 0, "empty");
  expectError(std::string("# x_m,y_m,w_tr_right_m,w_tr_left_m\n1,2,3,4\n\x01\x02\x03\x00\xff", 44), 3, "binary");
  expectError("\x89PNG\r\n\x1a\n\x00\x00", 1, "binary");
  expectError("hello\n", 1, "not a track file");
}

TEST_F(BadInput, CentreLineRows) {
  const std::string good = circleCsv(20.0, 60);
  expectError(withLine(good, 5, "1.0,2.0,1.5"), 5, "short row");
  expectError(withLine(good, 6, "1.0,2.0,1.5,1.5,9"), 6, "long row");
  expectError(withLine(good, 7, "1.0,abc,1.5,1.5"), 7, "y_m is not a number");
  expectError(withLine(good, 8, "1.0,,1.5,1.5"), 8, "empty y_m");
  expectError(withLine(good, 9, "nan,2.0,1.5,1.5"), 9, "not finite");
  expectError(withLine(good, 10, "1.0,inf,1.5,1.5"), 10, "not finite");
  expectError(withLine(good, 11, "2e6,2.0,1.5,1.5"), 11, "absurd");
  expectError(withLine(good, 12, "1.0,2.0,1.5,1e5"), 12, "absurd");
  expectError(withLine(good, 13, "1.0,2.0,1.5x,1.5"), 13, "not a number");
  expectError(withLine(good, 1, "# x,y,wr,wl"), 1, "header lacks");
}

TEST_F(BadInput, NonPositiveWidth) {
  const std::string good = circleCsv(20.0, 60);
  expectError(withLine(good, 4, "20,1,0.0,1.5"), 4, "non-positive width w_tr_right_m");
  expectError(withLine(good, 20, "-5,19,1.5,-0.5"), 20, "non-positive width w_tr_left_m");
}

TEST_F(BadInput, SafetyMarginLargerThanWidth) {
  TrackOptions o;
  o.safety_margin_m = 1.6;
  expectErrorAt(dir_.write("t.csv", circleCsv(20.0, 60)), 2, "safety margin", o);
}

TEST_F(BadInput, FewerThanFourPoints) {
  expectError(circleCsv(20.0, 3), 0, "fewer than 4");
  // A duplicated closing point does not count.
  std::string four = circleCsv(20.0, 3) + "20,0,1.5,1.5\n";
  expectError(four, 0, "fewer than 4");
}

TEST_F(BadInput, DuplicateConsecutivePoints) {
  const std::string good = circleCsv(20.0, 60);
  std::istringstream in(good);
  std::string lines[12];
  for (auto& l : lines) std::getline(in, l);
  expectError(withLine(good, 11, lines[9]), 11, "duplicates the previous point");
  // The closing point repeating the first is fine.
  EXPECT_NO_THROW(loadTrack(dir_.write("closed.csv", good + lines[1] + "\n")));
}

TEST_F(BadInput, LoopNotClosed) {
  std::ostringstream o;
  o << "# x_m,y_m,w_tr_right_m,w_tr_left_m\n";
  for (int i = 0; i <= 30; ++i)  // half a circle
    o << 20 * std::cos(kTwoPi * i / 60) << ',' << 20 * std::sin(kTwoPi * i / 60) << ",1.5,1.5\n";
  expectError(o.str(), 32, "loop not closed");
}

TEST_F(BadInput, SelfIntersectingCentreLine) {
  // Figure eight: x = 30 sin(2a), y = 20 sin(a) crosses itself at the origin.
  std::ostringstream o;
  o << "# x_m,y_m,w_tr_right_m,w_tr_left_m\n";
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double a = kTwoPi * (i + 0.5) / n;
    o << 30 * std::sin(2 * a) << ',' << 20 * std::sin(a) << ",1.5,1.5\n";
  }
  const std::string path = dir_.write("eight.csv", o.str());
  try {
    loadTrack(path);
    ADD_FAILURE() << "figure eight accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.message().find("crosses itself"), std::string::npos) << e.what();
    // The crossing at the origin is between points 100/101 and 200/1 (lines 102 and 2 or 201).
    EXPECT_TRUE(e.line() == 102 || e.line() == 201) << e.what();
  }
}

TEST_F(BadInput, WidthBeyondTheRadiusOfCurvature) {
  // Counter-clockwise circle of 5 m with 6 m to the left (its inside): the normals cross.
  const std::string path = dir_.write("tight.csv", circleCsv(5.0, 30, 6.0, 1.0));
  try {
    loadTrack(path);
    ADD_FAILURE() << "crossed normals accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.message().find("normals cross"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("at s = "), std::string::npos) << e.what();
    EXPECT_GE(e.line(), 2);
  }
}

TEST_F(BadInput, ConeCsvRows) {
  const std::string good = coneCsv();
  expectError(withLine(good, 5, "purple,1.0,2.0"), 5, "unknown cone tag 'purple'");
  expectError(withLine(good, 6, "blue,1.0"), 6, "short row");
  expectError(withLine(good, 7, "blue,1.0,two"), 7, "y is not a number");
  expectError(withLine(good, 8, "blue,nan,2.0"), 8, "not finite");
  expectError(withLine(good, 9, "blue,1.0,-3e6"), 9, "absurd");
  std::istringstream in(good);
  std::string lines[5];
  for (auto& l : lines) std::getline(in, l);
  // a cone listed twice is one cone seen twice: merged, and said so
  const ReferencePath twice = loadTrack(dir_.write("twice.csv", withLine(good, 12, lines[3])));
  ASSERT_TRUE(twice.mapReport().has_value());
  EXPECT_EQ(twice.mapReport()->merged, 1);
  ASSERT_EQ(twice.mapReport()->notes.size(), 1u);
  EXPECT_NE(twice.mapReport()->notes[0].find("(line 4) (line 12)"), std::string::npos) << twice.mapReport()->notes[0];
}

TEST_F(BadInput, ConesOfOnlyOneColour) {
  std::ostringstream o;
  o << "tag,x,y\n";
  for (int i = 0; i < 40; ++i) o << "blue," << 22 * std::cos(kTwoPi * i / 40) << ',' << 22 * std::sin(kTwoPi * i / 40) << '\n';
  expectError(o.str(), 0, "only one colour");
  expectError("cones_left: []\ncones_right:\n- [1, 2]\n- [2, 3]\n- [4, 1]\n", 0, "only one colour", "t.yaml");
}

TEST_F(BadInput, ConeYaml) {
  const std::string good = coneYaml();
  expectError(withLine(good, 4, "- [1.0, abc]"), 4, "is not a number", "a.yaml");
  expectError(withLine(good, 5, "- [.nan, 2.0]"), 5, "not finite", "b.yaml");
  expectError(withLine(good, 6, "- [1.0]"), 6, "expected [x, y]", "c.yaml");
  expectError(good + "cones_left: []\n", 63, "duplicate key 'cones_left'", "e.yaml");
  expectError("some_key: 3\nother: [1, 2]\n", 0, "not a cone map", "f.yaml");
  expectError("track:\n  left:\n  - position: [1, 2, 0]\n    class: purple\n", 4,
              "unknown cone class 'purple'", "g.yaml");
  expectError("track:\n  left:\n  - position: [1, 2, 0]\n    colour: blue\n", 4,
              "unknown cone key 'colour'", "h.yaml");
  expectError("track:\n  left:\n  - class: blue\n", 3, "without position", "i.yaml");
  expectError("- [1, 2]\n- [3, 4]\n", 0, "expected a YAML map", "j.yaml");
}

TEST_F(BadInput, YamlSyntaxErrorNamesTheLineWhereTheParserStops) {
  const std::string path = dir_.write("d.yaml", withLine(coneYaml(), 7, "- [1.0, 2.0"));
  try {
    loadTrack(path);
    ADD_FAILURE() << "syntax error accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_GE(e.line(), 7) << e.what();  // the unclosed list on line 7 is noticed a line or two later
    EXPECT_LE(e.line(), 9) << e.what();
    EXPECT_NE(e.message().find("YAML syntax"), std::string::npos) << e.what();
  }
}

TEST_F(BadInput, RawSamplesAndOptions) {
  std::vector<Eigen::Vector2d> c;
  for (int i = 0; i < 20; ++i) c.emplace_back(10 * std::cos(kTwoPi * i / 20), 10 * std::sin(kTwoPi * i / 20));
  std::vector<double> w(20, 1.0);
  auto bad = c;
  bad[3].x() = NAN;
  EXPECT_THROW(makeReferencePath(bad, w, w, "raw"), InputError);
  EXPECT_THROW(makeReferencePath(c, std::vector<double>(19, 1.0), w, "raw"), InputError);
  auto wbad = w;
  wbad[5] = -1.0;
  EXPECT_THROW(makeReferencePath(c, wbad, w, "raw"), InputError);
  TrackOptions o;
  o.smoothing = -1.0;
  EXPECT_THROW(makeReferencePath(c, w, w, "raw", o), InputError);
  o = {};
  o.resample_spacing_m = 0.0;
  EXPECT_THROW(makeReferencePath(c, w, w, "raw", o), InputError);
  o = {};
  o.safety_margin_m = NAN;
  EXPECT_THROW(makeReferencePath(c, w, w, "raw", o), InputError);
  EXPECT_NO_THROW(makeReferencePath(c, w, w, "raw"));
}

}  // namespace
}  // namespace codrive::track
