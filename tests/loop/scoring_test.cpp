// Scoring by the rules, on the world's cones: the stack plans on its map, the car is judged on
// the cones on the ground.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "loop/link.hpp"
#include "loop/closed_loop.hpp"
#include "loop/observers/scoring_observer.hpp"
#include "loop/race_setup.hpp"
#include "support/bundled_race.hpp"
#include "support/sim_test_util.hpp"
#include "support/temp_dir.hpp"

namespace codrive::sim {
namespace {

constexpr double kFullTurn_rad = 6.283185307179586;

/// A counter-clockwise cone ring, 4 m wide (blue on radius 20 m + shift, yellow 24 m + shift).
std::string writeRing(const codrive::test::TempDir& dir, const std::string& name, double shift_m) {
  std::ofstream f(dir.path() + "/" + name);
  f << "tag,x,y\n";
  for (const auto& [side, r, n] : {std::tuple{"blue", 20.0, 42}, std::tuple{"yellow", 24.0, 50}})
    for (int i = 0; i < n; ++i)
      f << side << ',' << (r + shift_m) * std::cos(kFullTurn_rad * i / n) << ','
        << (r + shift_m) * std::sin(kFullTurn_rad * i / n) << '\n';
  return dir.path() + "/" + name;
}

RunSummary drive(const std::string& world, const std::string& map, int laps) {
  RaceInputs in = testing::raceInputsFor(world);
  if (!map.empty()) in.map = testing::readTrack(map);
  const RaceSetup race = prepareRace(in);
  LoopOptions lo;
  lo.laps = laps;
  lo.keep_log = false;
  lo.scoring = loadScoringSettings(test::dataPath("config/scoring.yaml"));
  return runOnCar(race, testing::carInputsFor(), lo);
}

TEST(Scoring, TheShippedPenaltiesAreTheRules) {
  const ScoringSettings s = loadScoringSettings(test::dataPath("config/scoring.yaml"));
  EXPECT_DOUBLE_EQ(s.cone_down_or_out_s, 2.0);
  EXPECT_DOUBLE_EQ(s.off_course_s, 10.0);
  EXPECT_NE(s.rules.find("Formula Student"), std::string::npos);
}

TEST(Scoring, ABadScoringFileNamesItsLine) {
  const codrive::test::TempDir dir("scoring_bad_file");
  const std::string path = dir.path() + "/scoring.yaml";
  std::ofstream(path) << "scoring:\n  rules: x\n  cone_down_or_out_s: -1\n  off_course_s: 10\n";
  try {
    loadScoringSettings(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
  }
}

TEST(Scoring, ACarOnItsOwnMapOfTheWorldHitsNoCone) {
  const codrive::test::TempDir dir("scoring_own_map");
  const std::string world = writeRing(dir, "world.csv", 0.0);
  const RunSummary s = drive(world, "", 3);
  ASSERT_TRUE(s.completed) << s.failure;
  EXPECT_TRUE(s.cones_scored);
  EXPECT_TRUE(s.contacts.empty());
  EXPECT_TRUE(s.off_courses.empty());
  for (const LapRecord& l : s.laps) EXPECT_DOUBLE_EQ(l.scored_time_s, l.time_s);
}

TEST(Scoring, AMapShiftedIntoTheInfieldDrivesOverTheRealInnerCones) {
  // The stack's map puts the track 0.8 m towards the centre: hugging its inner edge (the fast
  // line on a circle), the body runs over the real blue cones, which the stack does not know.
  const codrive::test::TempDir dir("scoring_shifted_map");
  const std::string world = writeRing(dir, "world.csv", 0.0);
  const RunSummary s = drive(world, writeRing(dir, "map.csv", -0.8), 3);
  ASSERT_EQ(s.laps.size(), 3u) << s.failure;
  EXPECT_TRUE(s.left_track) << "judged on the world's edges";
  for (const LapRecord& l : s.laps) {
    EXPECT_GT(l.cones_hit, 30) << "lap " << l.lap;  // most of the 42 blue cones, each once a lap
    EXPECT_LE(l.cones_hit, 42) << "lap " << l.lap;
    EXPECT_EQ(l.off_courses, 0) << "the wheels stay on the track";
    EXPECT_DOUBLE_EQ(l.scored_time_s, l.time_s + 2.0 * l.cones_hit);
  }
  for (const ConeContact& c : s.contacts) {
    EXPECT_EQ(c.cone.cls, track::ConeClass::kBlue);
    EXPECT_NEAR(c.cone.position.norm(), 20.0, 1e-3);
    EXPECT_LT((Eigen::Vector2d(c.x_m, c.y_m) - c.cone.position).norm(), 2.0);
  }
  EXPECT_GT(s.best_scored_lap_s, s.best_lap_s + 60.0);
}

TEST(Scoring, AnOffCourseIsAllFourWheelsOutsideCountedOnceEachTime) {
  const codrive::test::TempDir dir("scoring_off_course");
  const World world = worldOf(track::readTrackFile(writeRing(dir, "world.csv", 0.0)));  // centre on radius 22 m, 2 m each side
  const CarParams& car = test::defaultCar();
  LapMonitor laps(*world.track, 0.0, 1.45, 0.70);
  Link<PlantReport> truth(0.0, 4);
  ScoringObserver scoring(world, {1.45, 0.70}, car.chassis, laps, truth);
  // heading along the circle (counter-clockwise) at radius r, angle a
  auto at = [&](double t, double r, double a) {
    PlantReport p;
    p.t_s = t;
    p.truth.x_m = r * std::cos(a);
    p.truth.y_m = r * std::sin(a);
    p.truth.psi_rad = a + 0.25 * kFullTurn_rad;
    truth.send(t, p);
    truth.receive(t);
    laps.update(t, p.truth.x_m, p.truth.y_m, p.truth.psi_rad);
    scoring.observe(t);
  };
  double t = 0.0;
  for (double r : {22.0, 22.0, 25.5, 25.5, 22.0, 18.5, 18.5, 22.0, 23.5}) {
    t += 0.01;
    at(t, r, 0.1 * t);
  }
  RunSummary s;
  scoring.writeTo(s);
  // out at 25.5 m (wheels beyond 24.6 m: all outside the yellow boundary at 24 m) and at
  // 18.5 m (all inside the blue one at 20 m); 23.5 m has the outer wheels out only
  ASSERT_EQ(s.off_courses.size(), 2u);
  EXPECT_NEAR(std::hypot(s.off_courses[0].x_m, s.off_courses[0].y_m), 25.5, 1e-9);
  EXPECT_NEAR(std::hypot(s.off_courses[1].x_m, s.off_courses[1].y_m), 18.5, 1e-9);
}

}  // namespace
}  // namespace codrive::sim
