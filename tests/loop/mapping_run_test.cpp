// The full stack on maps as a mapping run makes them (position noise, missed cones, cones
// seen twice, colour errors): its TRO on twenty of each bundled Formula Student map, judged
// against the true cones, and the car planning on one of them, driving and scored in the true
// world.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <vector>

#include "planning/raceline_clearance.hpp"
#include "loop/closed_loop.hpp"
#include "support/bundled_race.hpp"
#include "loop/race_setup.hpp"
#include "support/sim_test_util.hpp"
#include "track/reference_path.hpp"

namespace codrive::sim {
namespace {

constexpr track::MapErrors kMappingRun{0.15, 0.15, 0.10, 2};  // noise, 15 % missed, 10 % twice, 2 colours wrong

RaceInputs fullStackOn(const std::string& name) {
  return testing::raceInputsFor(test::dataPath("data/tracks/" + name + "_cones.csv"));
}

class TroOnMappingRunMaps : public ::testing::TestWithParam<const char*> {};

// Every map builds and its TRO is optimal; the line's body-to-cone clearance is judged against
// the true cones. The lap stays within 5 % of the exact map's (noise and missed cones narrow
// the track as the stack sees it), and most lines keep 0.2 m from every true cone.
TEST_P(TroOnMappingRunMaps, EveryMapOfTwentyIsOptimal) {
  RaceInputs in = fullStackOn(GetParam());
  const RaceSetup exact = prepareRace(in);
  const track::ConeIndex& truth = *exact.world.cones;
  const track::BodyFootprint body{exact.vehicle.corner_length_m, exact.vehicle.corner_width_m};
  in.map_errors = kMappingRun;
  std::vector<double> clearances;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    in.map_seed = seed;
    RaceSetup r;
    ASSERT_NO_THROW(r = prepareRace(in)) << GetParam() << " map " << seed;
    EXPECT_LT(r.tro.lap_time_s, 1.05 * exact.tro.lap_time_s) << GetParam() << " map " << seed;
    clearances.push_back(planning::racelineClearance(r.line, body, truth)->clearance_m);
  }
  std::sort(clearances.begin(), clearances.end());
  EXPECT_GT(clearances[10], 0.2) << GetParam() << ": the median line's clearance to the true cones";
  RecordProperty("smallest_clearance_m", std::to_string(clearances.front()));
  std::cout << GetParam() << ": body-to-true-cone clearance over 20 maps: smallest " << clearances.front()
            << " m, median " << clearances[10] << " m (exact map " << planning::racelineClearance(exact.line, body, truth)->clearance_m
            << " m)\n";
}

INSTANTIATE_TEST_SUITE_P(Bundled, TroOnMappingRunMaps,
                         ::testing::Values("fsg2019", "fsg2023", "fse2023", "fss2019", "fsi_fssim"));

class FullStackOnAMappingRunsMap : public ::testing::TestWithParam<const char*> {};

TEST_P(FullStackOnAMappingRunsMap, DrivesTenLapsWithoutAConeOrAnOffCourse) {
  RaceInputs in = fullStackOn(GetParam());
  in.map_errors = kMappingRun;
  in.map_seed = 1;
  const RaceSetup race = prepareRace(in);
  ASSERT_TRUE(race.track->mapReport().has_value());
  EXPECT_EQ(race.track->mapReport()->resided, 2) << "both colour errors found";
  LoopOptions lo;
  lo.laps = 10;
  lo.keep_log = false;
  const RunSummary s = runOnCar(race, testing::carInputsFor(), lo);
  ASSERT_TRUE(s.completed) << s.failure;
  EXPECT_TRUE(s.off_courses.empty());
  EXPECT_TRUE(s.cones_scored);
  EXPECT_TRUE(s.contacts.empty()) << s.contacts.size() << " cones touched";
  int per_lap = 0;
  for (const LapRecord& l : s.laps) per_lap += l.cones_hit;
  EXPECT_LE(per_lap, static_cast<int>(s.contacts.size())) << "the laps' counts come from the contacts";
  RecordProperty("cones_hit", static_cast<int>(s.contacts.size()));
  std::cout << GetParam() << ": best lap " << s.best_lap_s << " s (TRO on the map " << race.tro.lap_time_s
            << " s), cones hit " << s.contacts.size() << "\n";
}

INSTANTIATE_TEST_SUITE_P(Bundled, FullStackOnAMappingRunsMap,
                         ::testing::Values("fsg2019", "fsg2023", "fse2023", "fss2019", "fsi_fssim"));

}  // namespace
}  // namespace codrive::sim
