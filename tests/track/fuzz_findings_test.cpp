// Inputs found by fuzzing the track readers (fuzz/, README "Bad input and fuzzing"): each was a
// crash, a hang or an exception other than InputError before its fix, and must stay an
// InputError naming the file (and the line where one is at fault).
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
  testing::TempDir dir_;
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
  // length) before the map was refused; now the growth itself is the error.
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
  expectRejected("crossing.csv", map, 0, "does not settle");
}

}  // namespace
}  // namespace codrive::track
