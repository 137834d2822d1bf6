// The full stack on the nominal car, planning on a map as a mapping run makes it (position
// noise, missed cones, cones seen twice, colour errors), driving and scored in the true world.
#include <gtest/gtest.h>

#include "sim/closed_loop/closed_loop.hpp"
#include "sim/closed_loop/race_setup.hpp"
#include "sim_test_util.hpp"

namespace codrive::sim {
namespace {

class FullStackOnAMappingRunsMap : public ::testing::TestWithParam<const char*> {};

TEST_P(FullStackOnAMappingRunsMap, DrivesTenLapsWithoutAnOffCourse) {
  RaceInputs in;
  in.track_file = test::dataPath(std::string("data/tracks/") + GetParam() + "_cones.csv");
  in.vehicle_file = test::vehiclePath();
  in.mpc_file = test::dataPath("config/mpc.yaml");
  in.tro_file = test::dataPath("config/tro.yaml");
  in.stack = loadStack(test::dataPath("config/stacks.yaml"), "full");
  in.map_errors = {0.15, 0.15, 0.10, 2};  // the mapping run: noise, 15 % missed, 10 % twice, 2 colours wrong
  in.map_seed = 1;
  const RaceSetup race = prepareRace(in);
  ASSERT_TRUE(race.track->mapReport().has_value());
  EXPECT_EQ(race.track->mapReport()->resided, 2) << "both colour errors found";
  LoopOptions lo;
  lo.laps = 10;
  lo.keep_log = false;
  const RunSummary s = runOnCar(race, {test::vehiclePath(), test::dataPath("config/llc.yaml")}, lo);
  ASSERT_TRUE(s.completed) << s.failure;
  EXPECT_TRUE(s.off_courses.empty());
  EXPECT_TRUE(s.cones_scored);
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
