// Inputs found by fuzzing the track readers (fuzz/, docs/testing.md), or by
// hand while reviewing what the fuzzers reach: each was a crash, a hang or an exception other
// than InputError before its fix, and must stay an InputError naming the file (and the line
// where one is at fault).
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

class FuzzFinding : public ::testing::Test {
 protected:
  /// Expects loadTrack to reject `content` with an InputError naming the file, at `line`
  /// (-1: any line), with `what` in its message.
  void expectRejected(const std::string& name, const std::string& content, int line, const std::string& what) {
    const std::string path = dir_.write(name, content);
    try {
      loadTrack(path);
      ADD_FAILURE() << "accepted " << name;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      if (line >= 0) {
        EXPECT_EQ(e.line(), line) << e.what();
      }
      EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
    }
  }
  test::TempDir dir_;
};

TEST_F(FuzzFinding, ConeYamlWithBothBoundariesTheSameCones) {
  // cone_yaml: a YAML alias made the right boundary the left one; the centre iteration thinned
  // to nothing and the spline's std::invalid_argument escaped.
  expectRejected("alias.yaml", "cones_left: &l\n- [0, 0]\n- [5, 0]\n- [5, 5]\ncones_right: *l\n", 2,
                 "also a blue cone");
}

TEST_F(FuzzFinding, ConeCsvWithAConeOfBothColours) {
  std::ostringstream o;
  o << "tag,x,y\n";
  for (int i = 0; i < 20; ++i) o << "blue," << 22 * std::cos(kTwoPi * i / 20) << ',' << 22 * std::sin(kTwoPi * i / 20) << '\n';
  for (int i = 0; i < 20; ++i) o << "yellow," << 18 * std::cos(kTwoPi * i / 20) << ',' << 18 * std::sin(kTwoPi * i / 20) << '\n';
  o << "yellow,22,0\n";  // line 42: on the first blue cone
  expectRejected("both.csv", o.str(), 42, "also a blue cone (line 2)");
}

TEST_F(FuzzFinding, CrossingConeBoundariesAreRefusedWithoutDivergingFirst) {
  // cone_csv (timeout): a yellow cone moved outside the blue ring. The centre iteration
  // between the crossing boundaries grew by half each time (to 30 times the boundaries'
  // length) before the map was refused; now the map builder refuses it first.
  const std::string map =
      "tag,x,y\n"
      "blue,22.00,0.00\n"
      "blue,20.33,8.42\n"
      "blue,15.56,15.56\n"
      "blue,8.42,20.33\n"
      "blue,0.00,22.00\n"
      "blue,-8.42,20.33\n"
      "blue,-15.56,15.56\n"
      "blue,-20.33,8.42\n"
      "blue,-22.00,0.00\n"
      "blue,-20.33,-8.42\n"
      "blue,-15.56,-15.56\n"
      "blue,-8.42,-20.33\n"
      "blue,-0.00,-22.00\n"
      "blue,8.42,-20.33\n"
      "blue,15.56,-15.56\n"
      "blue,20.33,-8.42\n"
      "yellow,18.00,0.00\n"
      "yellow,16.63,6.89\n"
      "yellow,12,73,12.73\n"
      "yellow,6.89,16.63\n"
      "yellow,0.00,18.00\n"
      "yellow,-6.89,16.63\n"
      "yellow,-12.73,12.73\n"
      "yellow,-16.63,6.89\n"
      "yellow,-47.00,0.00\n"
      "yellow,-16.63,-6.89\n"
      "yellow,-12.73,-12.73\n"
      "yellow,-6.89,-16.63\n"
      "yellow,-0.00,-18.00\n"
      "yellow,6.89,-16.63\n"
      "yellow,0x1p3,-12.73\n"
      "yellow,16.63,-6.89\n";
  // the map builder tries the cones off their boundaries as colour errors, finds too many
  expectRejected("crossing.csv", map, -1, "cross or swap sides");
}

TEST_F(FuzzFinding, LapLongerThanAnyTrack) {
  // By hand: four points 220 km apart made a 964 km lap, built at 0.5 m spacing (1.9 million
  // knots, minutes of work) and accepted.
  expectRejected("huge.csv",
                 "# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,5,5\n220000,0,5,5\n220000,220000,5,5\n0,220000,5,5\n", 0,
                 "longer than any track");
}

TEST_F(FuzzFinding, ConeMapLargerThanAnyTrack) {
  // By hand: six blue and six yellow cones on rings of 100 km radius took 40 s to refuse (a
  // centre sample every metre of a 600 km boundary, eight times over).
  std::ostringstream o;
  for (int i = 0; i < 6; ++i) o << "blue," << 1e5 * std::cos(kTwoPi * i / 6) << ',' << 1e5 * std::sin(kTwoPi * i / 6) << '\n';
  for (int i = 0; i < 6; ++i) o << "yellow," << 0.99e5 * std::cos(kTwoPi * i / 6) << ',' << 0.99e5 * std::sin(kTwoPi * i / 6) << '\n';
  expectRejected("huge_cones.csv", o.str(), 0, "longer than any track");
}

TEST_F(FuzzFinding, ConeYamlAliasBomb) {
  // By hand: ten aliases of ten aliases ... (a "billion laughs") made the duplicate-key check
  // visit 10^10 nodes of a 600-byte file.
  std::ostringstream o;
  o << "cones_left: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  std::string previous = "a";
  for (const char* name : {"b", "c", "d", "e", "f", "g", "h", "i", "j"}) {
    o << name << ": &" << name << " [";
    for (int k = 0; k < 10; ++k) o << (k ? ", *" : "*") << previous;
    o << "]\n";
    previous = name;
  }
  expectRejected("laughs.yaml", o.str(), -1, "aliases expand the document");
}

}  // namespace
}  // namespace codrive::track
