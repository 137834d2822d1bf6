// Centre line from cone maps, against a synthetic track whose centre line is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "core/angles.hpp"
#include "track/polyline.hpp"
#include "track/reference_path.hpp"
#include "track_test_support.hpp"

namespace codrive::track {
namespace {

using core::kTwoPi;

/// Ellipse centre line (semi-axes 50 m and 30 m, tightest radius 18 m), counter-clockwise,
/// with a varying half width; cones at the edges at irregular spacing (1.2 to 2.5 m).
class SyntheticConeTrack {
 public:
  explicit SyntheticConeTrack(bool clockwise) : clockwise_(clockwise) {
    const int m = 200000;
    double acc = 0.0;
    Eigen::Vector2d prev = at(0.0);
    for (int i = 0; i < m; ++i) {
      const Eigen::Vector2d q = at(kTwoPi * i / m);
      acc += (q - prev).norm();
      prev = q;
      theta_.push_back(kTwoPi * i / m);
      s_.push_back(acc);
    }
    length_ = acc + (at(0.0) - prev).norm();
    for (int i = 0; i < m; i += 10) truth_.push_back(at(theta_[i]));

    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> gap(1.2, 2.5);
    for (int side : {+1, -1}) {
      for (double s = gap(rng) * 0.5; s < length_ - 1.0; s += gap(rng)) {
        const Eigen::Vector2d c = point(s), n = leftNormal(s);
        (side > 0 ? left_ : right_).push_back(c + side * halfWidth(s) * n);
      }
    }
    start_s_ = 0.3 * length_;
    const Eigen::Vector2d c = point(start_s_), n = leftNormal(start_s_);
    for (double side : {+1.0, -1.0})
      for (double ds : {-0.6, 0.6})
        big_orange_.push_back(c + ds * tangent(start_s_) + side * (halfWidth(start_s_) + 0.4) * n);
    orange_.push_back(point(0.5 * length_) + 6.0 * leftNormal(0.5 * length_));  // ignored
  }

  double length() const { return length_; }
  double startS() const { return start_s_; }
  Eigen::Vector2d point(double s) const { return at(thetaAt(s)); }
  Eigen::Vector2d tangent(double s) const {
    return (point(s + 1e-4) - point(s - 1e-4)).normalized();
  }
  Eigen::Vector2d leftNormal(double s) const {
    const Eigen::Vector2d t = tangent(s);
    return {-t.y(), t.x()};
  }
  double halfWidth(double s) const { return 2.0 + 0.3 * std::sin(3.0 * kTwoPi * s / length_); }

  /// Distance to the true centre line and the true arc length of the nearest point.
  std::pair<double, double> nearest(const Eigen::Vector2d& q) const {
    const PolylinePoint c = closestPoint(truth_, q);
    const double s = s_[c.segment * 10] + (c.point - truth_[c.segment]).norm();
    return {c.distance, s};
  }

  std::string csv(bool header, bool shuffled) const {
    std::ostringstream o;
    o.precision(10);
    if (header) o << "tag,x,y,direction,id\n";
    auto emit = [&](const char* tag, std::vector<Eigen::Vector2d> cones) {
      if (shuffled) std::shuffle(cones.begin(), cones.end(), std::mt19937(9));
      for (const auto& c : cones) o << tag << ',' << c.x() << ',' << c.y() << ",0.0,7\n";
    };
    emit("blue", left_);
    emit("yellow", right_);
    emit("orange", orange_);
    emit("big_orange", big_orange_);
    return o.str();
  }

  std::string fssimYaml() const {
    std::ostringstream o;
    o.precision(10);
    auto list = [&](const char* key, const std::vector<Eigen::Vector2d>& cones) {
      o << key << ":\n";
      for (const auto& c : cones) o << "- - " << c.x() << "\n  - " << c.y() << "\n";
    };
    list("cones_left", left_);
    list("cones_orange", orange_);
    list("cones_orange_big", big_orange_);
    list("cones_right", right_);
    o << "starting_pose_front_wing:\n- 0.0\n- 0.0\n- 0.0\n";
    return o.str();
  }

  std::string pacsimYaml() const {
    std::ostringstream o;
    o.precision(10);
    o << "track:\n  version: 1.0\n  lanesFirstWithLastConnected: true\n";
    auto lane = [&](const char* key, const std::vector<Eigen::Vector2d>& cones, const char* cls) {
      o << "  " << key << ":\n";
      for (const auto& c : cones)
        o << "  - position: [" << c.x() << ", " << c.y() << ", 0.0]\n    class: " << cls << "\n";
    };
    lane("left", left_, "blue");
    lane("right", right_, "yellow");
    o << "  left_extra_ignored: 3\n";
    o << "  time_keeping: []\n  unknown:\n";  // the start cones, classed big_orange
    for (const auto& c : big_orange_)
      o << "  - position: [" << c.x() << ", " << c.y() << ", 0.0]\n    class: big_orange\n";
    const std::string text = o.str();
    return text;
  }

 private:
  Eigen::Vector2d at(double theta) const {
    const double y = 30.0 * std::sin(theta);
    return {50.0 * std::cos(theta), clockwise_ ? -y : y};
  }
  double thetaAt(double s) const {
    s = core::wrapPeriodic(s, length_);
    const auto it = std::lower_bound(s_.begin(), s_.end(), s);
    if (it == s_.end())
      return theta_.back() + (kTwoPi - theta_.back()) * (s - s_.back()) / (length_ - s_.back());
    const std::size_t i = static_cast<std::size_t>(it - s_.begin());
    if (i == 0) return 0.0;
    const double f = (s - s_[i - 1]) / (s_[i] - s_[i - 1]);
    return theta_[i - 1] + f * (theta_[i] - theta_[i - 1]);
  }

  bool clockwise_;
  std::vector<double> theta_, s_;
  double length_ = 0.0, start_s_ = 0.0;
  Loop truth_;
  std::vector<Eigen::Vector2d> left_, right_, orange_, big_orange_;
};

void expectMatchesTruth(const ReferencePath& p, const SyntheticConeTrack& truth, bool clockwise) {
  EXPECT_NEAR(p.length() / truth.length(), 1.0, 2e-3);
  EXPECT_EQ(p.clockwise(), clockwise);
  double worst_centre = 0.0, worst_width = 0.0;
  for (double s = 0.0; s < p.length(); s += 0.5) {
    const auto [distance, s_true] = truth.nearest(p.position(s));
    worst_centre = std::max(worst_centre, distance);
    const double w = truth.halfWidth(s_true);
    worst_width = std::max({worst_width, std::abs(p.widthLeft(s) - w), std::abs(p.widthRight(s) - w)});
  }
  EXPECT_LT(worst_centre, 0.05);
  EXPECT_LT(worst_width, 0.05);
  // Start/finish at the big orange cones, driving the way the cones say.
  EXPECT_LT((p.position(0.0) - truth.point(truth.startS())).norm(), 0.05);
  const Eigen::Vector2d t = truth.tangent(truth.startS());
  EXPECT_NEAR(core::wrapAngle(p.heading(0.0) - std::atan2(t.y(), t.x())), 0.0, 0.01);
}

class ConeTrack : public ::testing::TestWithParam<bool> {};

TEST_P(ConeTrack, CsvWithHeaderMatchesTruth) {
  const SyntheticConeTrack truth(GetParam());
  test::TempDir dir;
  expectMatchesTruth(loadTrack(dir.write("cones.csv", truth.csv(true, false))), truth, GetParam());
}

TEST_P(ConeTrack, ShuffledCsvWithoutHeaderMatchesTruth) {
  const SyntheticConeTrack truth(GetParam());
  test::TempDir dir;
  expectMatchesTruth(loadTrack(dir.write("cones.txt", truth.csv(false, true))), truth, GetParam());
}

TEST_P(ConeTrack, FssimYamlMatchesTruth) {
  const SyntheticConeTrack truth(GetParam());
  test::TempDir dir;
  expectMatchesTruth(loadTrack(dir.write("cones.yaml", truth.fssimYaml())), truth, GetParam());
}

TEST_P(ConeTrack, PacsimYamlMatchesTruth) {
  const SyntheticConeTrack truth(GetParam());
  test::TempDir dir;
  // Content decides the format, not the name.
  expectMatchesTruth(loadTrack(dir.write("cones.csv", truth.pacsimYaml())), truth, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Direction, ConeTrack, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Clockwise" : "CounterClockwise"; });

TEST(ConeTrack, SafetyMarginIsSubtractedFromConeWidths) {
  const SyntheticConeTrack truth(false);
  test::TempDir dir;
  const std::string file = dir.write("cones.csv", truth.csv(true, false));
  const ReferencePath a = loadTrack(file);
  TrackOptions o;
  o.safety_margin_m = 0.8;
  const ReferencePath b = loadTrack(file, o);
  for (double s = 0.0; s < a.length(); s += 3.0) {
    EXPECT_NEAR(b.widthLeft(s), a.widthLeft(s) - 0.8, 1e-6);
    EXPECT_NEAR(b.widthRight(s), a.widthRight(s) - 0.8, 1e-6);
  }
}

TEST(ConeTrack, WithoutBigOrangeConesTheFirstConePairStarts) {
  const SyntheticConeTrack truth(false);
  test::TempDir dir;
  std::string text = truth.csv(true, false);
  std::string kept;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("big_orange", 0) != 0) kept += line + "\n";
  const ReferencePath p = loadTrack(dir.write("cones.csv", kept));
  // The first blue cone sits at s = 0.6 to 1.25 m of the truth: the start is near there.
  const auto [distance, s_true] = truth.nearest(p.position(0.0));
  EXPECT_LT(distance, 0.05);
  const double d = core::wrapPeriodic(s_true - 0.9, truth.length());
  EXPECT_LT(std::min(d, truth.length() - d), 1.5);
}

}  // namespace
}  // namespace codrive::track
