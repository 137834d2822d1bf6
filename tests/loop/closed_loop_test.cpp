// The full stack in closed loop on the four-wheel simulator: MPC-Curv 40 Hz, LLC 200 Hz, motor
// control 1 kHz, noisy, lagged and biased estimates, every link delay on (sensors, the MPC's
// computation, steering dead time, torque bus). The planning model is the one identified from
// the plant (the bundled vehicle file), not the plant's own figures. The stack stays on the
// track for ten laps, close to the TRO bound, on the bundled circuit and on three competition
// tracks; the paper's baseline (no M_tv, steering-based LLC) laps them more slowly.
#include <gtest/gtest.h>

#include "support/bundled_race.hpp"
#include "loop/closed_loop.hpp"

namespace codrive::sim {
namespace {

RunSummary drive(const std::string& track_file, int laps, const std::string& stack = "full") {
  const RaceInputs in = testing::bundledRaceInputs(stack, track_file);
  RaceSetup race = testing::preparedWithoutDeadline(in);
  LoopOptions opt;
  opt.laps = laps;
  opt.keep_log = false;
  opt.noise = true;
  return runOnCar(race, testing::carInputsFor(), opt);
}

void expectFastAndOnTrack(const RunSummary& s, int laps, double max_ratio) {
  EXPECT_GT(s.delays.mpc_computation_s, 0.0) << "the plan reaches the LLC after its computation time";
  ASSERT_TRUE(s.completed) << s.failure;
  ASSERT_EQ(static_cast<int>(s.laps.size()), laps);
  EXPECT_FALSE(s.left_track) << "body beyond the edge by " << s.max_abs_n_excess_m << " m";
  for (const LapRecord& l : s.laps) {
    if (l.lap >= 2) {
      EXPECT_LE(l.time_s, max_ratio * s.tro_lap_time_s) << "flying lap " << l.lap;
    }
  }
  // The plant is a different car from the identified planning model the TRO bound is computed on,
  // and TRO's forward Euler at 0.5 m carries its own discretisation error: the stack may beat the
  // bound by a few tenths of a percent. A lap-timing fault (a missed or shortened lap) shows as far more.
  EXPECT_GE(s.best_lap_s, 0.98 * s.tro_lap_time_s) << "far faster than the offline optimum: lap timing is off";
  EXPECT_LT(s.yaw_rate_rms_relative_1, 0.2) << "the LLC tracks the planned yaw rate";
  EXPECT_GT(s.slip_band_fraction_1, 0.95) << "traction control keeps the slip ratio in its band";
  EXPECT_EQ(s.emergency_activations, 0) << "the safety layer took over: " << s.emergency_cause;
  std::cout << s.track << ": TRO " << s.tro_lap_time_s << " s, best " << s.best_lap_s << " s, mean " << s.mean_lap_s
            << " s, yaw-rate RMS " << s.yaw_rate_rms_error_radps << " rad/s, emergency " << s.emergency_activations
            << ", MPC failures " << s.mpc_failures
            << ", MPC median " << s.mpc.median_ms << " ms, max " << s.mpc.max_ms << " ms\n";
}

TEST(FullStackOnCar, TenLapsOnTheDefaultCircuit) {
  const RunSummary s = drive(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv", 10);
  expectFastAndOnTrack(s, 10, 1.07);
  EXPECT_LE(s.best_lap_s, 1.06 * s.tro_lap_time_s);
}

/// The baseline on the same track: it completes its laps, the flying ones within 5 cm of the
/// edge (it has no yaw-rate tracking of the plan and grazes the edge now and then; its launch may
/// run wider: without M_tv the car overshoots the plan's first move onto the line), more slowly
/// than the full stack.
void expectBaselineSlower(const std::string& track, const RunSummary& full, int laps) {
  const RunSummary base = drive(track, laps, "baseline");
  ASSERT_TRUE(base.completed) << base.failure;
  ASSERT_EQ(static_cast<int>(base.laps.size()), laps);
  for (const LapRecord& l : base.laps) {
    EXPECT_LT(l.max_abs_n_excess_m, l.lap >= 2 ? 0.05 : 0.2) << "baseline lap " << l.lap << " beyond the edge";
  }
  EXPECT_GE(base.best_lap_s, 0.98 * base.tro_lap_time_s) << "the baseline's own TRO line (no M_tv) bounds it";
  EXPECT_GT(base.best_lap_s, full.best_lap_s) << "torque vectoring in the plan and the LLC gains time";
  EXPECT_GT(base.tro_lap_time_s, full.tro_lap_time_s) << "even the optimum is slower without M_tv";
  EXPECT_EQ(base.emergency_activations, 0) << "the safety layer took over: " << base.emergency_cause;
  std::cout << base.track << " baseline: TRO " << base.tro_lap_time_s << " s, best " << base.best_lap_s
            << " s, mean " << base.mean_lap_s << " s, MPC failures " << base.mpc_failures << "; full: TRO "
            << full.tro_lap_time_s << " s, best " << full.best_lap_s << " s, mean " << full.mean_lap_s << " s\n";
}

/// Ten laps of the full stack within 1.06 of TRO, then three of the baseline, more slowly.
void expectTenFastLapsAndTheBaselineSlower(const std::string& track) {
  const RunSummary s = drive(track, 10);
  expectFastAndOnTrack(s, 10, 1.07);
  EXPECT_LE(s.best_lap_s, 1.06 * s.tro_lap_time_s);
  expectBaselineSlower(track, s, 3);
}

TEST(FullStackOnCar, TenLapsOnFsg2019AndTheBaselineSlower) {
  expectTenFastLapsAndTheBaselineSlower(std::string(CODRIVE_DATA_DIR) + "/data/tracks/fsg2019_cones.csv");
}

TEST(FullStackOnCar, TenLapsOnFse2023AndTheBaselineSlower) {
  // the tightest of the competition tracks: slaloms and hairpins at 8-12 m/s
  expectTenFastLapsAndTheBaselineSlower(std::string(CODRIVE_DATA_DIR) + "/data/tracks/fse2023_cones.csv");
}

TEST(FullStackOnCar, TenLapsOnFsg2023) {
  // the longest of them (316 m), from its cone map in the PacSim layout
  const RunSummary s = drive(std::string(CODRIVE_DATA_DIR) + "/data/tracks/fsg2023_cones.yaml", 10);
  expectFastAndOnTrack(s, 10, 1.07);
  EXPECT_LE(s.best_lap_s, 1.06 * s.tro_lap_time_s);
}

TEST(BaselineOnCar, LapsTheDefaultCircuitSlowerThanTheFullStack) {
  const std::string track = std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv";
  const RunSummary full = drive(track, 4);
  ASSERT_TRUE(full.completed) << full.failure;
  expectBaselineSlower(track, full, 4);
}

}  // namespace
}  // namespace codrive::sim
