// The safety layer in the closed loop on the four-wheel car: it takes over and the emergency
// planner stops the car inside the track when a plan leaves the track, when the MPC fails
// again and again, and when the state estimate turns NaN. The faults are injected into the
// loop's messages after the car is up to speed; everything else is the shipped configuration.
// On its own, the safety layer keeps the MPC through fewer failures than the MPC's re-start and
// judges plans against the real edges only from a pose inside the track. The shipped settings
// load strictly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "support/bundled_race.hpp"
#include "core/error.hpp"
#include "planning/emergency_planner.hpp"
#include "loop/link.hpp"
#include "loop/closed_loop.hpp"
#include "loop/components/safety_component.hpp"
#include "support/bundled_vehicle.hpp"
#include "support/temp_dir.hpp"

namespace codrive::sim {
namespace {

constexpr double kFaultAt_s = 4.0;  // well after the launch, at racing speed

const std::string kMpcFile = std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml";

/// The shipped safety layer (the settings have no values of their own).
planning::EmergencySettings bundledEmergency() {
  return planning::loadEmergencySettings(kMpcFile, planning::loadMpcSettings(kMpcFile).reinit_after_failures);
}

RunSummary driveWith(const LoopFaults& faults) {
  const RaceInputs in = testing::bundledRaceInputs();
  RaceSetup race = testing::preparedWithoutDeadline(in);
  LoopOptions opt;
  opt.laps = 1;
  opt.keep_log = true;
  opt.max_time_s = kFaultAt_s + 10.0;  // the stop from about 18 m/s takes 2-3 s; then the run ends
  opt.faults = faults;
  return runOnCar(race, testing::carInputsFor(), opt);
}

/// The safety layer took over for this cause after the fault, the car stands, and its body
/// never left the track.
void expectStoppedInside(const RunSummary& s, const std::string& cause) {
  ASSERT_FALSE(s.log.empty());
  EXPECT_GT(s.emergency_activations, 0);
  EXPECT_EQ(s.emergency_cause, cause);
  const auto first = std::find_if(s.log.begin(), s.log.end(), [](const LogRow& r) { return r.emergency; });
  ASSERT_NE(first, s.log.end());
  EXPECT_GE(first->t_s, kFaultAt_s) << "no take-over before the fault";
  EXPECT_GT(first->truth.vx_mps, 8.0) << "the fault came at speed (the true speed: the estimate may be the fault)";
  EXPECT_LT(s.final_speed_mps, 0.1) << "the car stands";
  EXPECT_NE(s.failure.find("safe stop"), std::string::npos) << "the run ends in the safe stop: " << s.failure;
  EXPECT_EQ(s.max_abs_n_excess_m, 0.0) << "the body never went past the edge";
  EXPECT_FALSE(s.left_track);
  std::cout << cause << ": take-over at " << first->t_s << " s, " << first->truth.vx_mps << " m/s; final speed "
            << s.final_speed_mps << " m/s, emergency for " << s.emergency_time_s << " s\n";
}

TEST(EmergencyStop, APlanThatLeavesTheTrack) {
  LoopFaults f;
  // from the fault on, each plan swerves left: 0.5 m further off the line every stage
  f.plan = [](double t_s, PlanMessage& m) {
    if (t_s < kFaultAt_s) return;
    for (std::size_t k = 0; k < m.plan_n_m.size(); ++k) m.plan_n_m[k] += 0.5 * k;
  };
  expectStoppedInside(driveWith(f), "plan_leaves_track");
}

TEST(EmergencyStop, RepeatedMpcFailures) {
  LoopFaults f;
  // from the fault on, every solve fails (the MPC's targets stay its shifted previous plan)
  f.plan = [failures = 0](double t_s, PlanMessage& m) mutable {
    if (t_s < kFaultAt_s) return;
    m.ok = false;
    m.consecutive_failures = ++failures;
  };
  expectStoppedInside(driveWith(f), "mpc_failures");
}

TEST(EmergencyStop, ANonFiniteEstimate) {
  LoopFaults f;
  // 50 ms of NaN estimates (a dropped-out localisation), then good ones again
  f.estimate = [](double t_s, VehicleState& x) {
    if (t_s < kFaultAt_s || t_s > kFaultAt_s + 0.05) return;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    x.x_m = x.y_m = x.psi_rad = x.vx_mps = x.vy_mps = x.r_radps = nan;
  };
  expectStoppedInside(driveWith(f), "non_finite_estimate");
}

/// The safety layer alone, on the default circuit's start, fed over its links.
struct SafetyAlone : ::testing::Test {
  std::shared_ptr<const track::ReferencePath> track = std::make_shared<const track::ReferencePath>(
      track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv", {}));
  model::VehicleParams vehicle = codrive::testing::bundledVehicle();
  Link<VehicleState> estimate{0.0, 2};
  Link<PlanMessage> plan{0.0, 2};
  Link<TargetsMessage> targets{0.0, 2};
  SafetyComponent safety{vehicle, bundledEmergency(), track, {1.0, 0.7}, {estimate, plan, targets}};
  double t = 0.0;

  /// One tick: the car at lateral offset n_m, a plan along the centre line at offset plan_n_m.
  TakeOver tick(double n_m, double plan_n_m, int failures = 0) {
    const Eigen::Vector2d p = track->position(5.0);
    const double psi = track->heading(5.0);
    VehicleState x;
    x.t_s = t;  // stamped now: the safety layer takes an estimate that stops coming over
    x.x_m = p.x() - std::sin(psi) * n_m;
    x.y_m = p.y() + std::cos(psi) * n_m;
    x.psi_rad = psi;
    x.vx_mps = 10.0;
    estimate.send(t, x);
    PlanMessage m;
    m.t_s = t;
    m.ok = failures == 0;
    m.consecutive_failures = failures;
    for (int k = 0; k <= 40; ++k) {
      m.plan_s_m.push_back(5.0 + 0.375 * k);
      m.plan_n_m.push_back(plan_n_m);
      m.plan_mu_rad.push_back(0.0);
    }
    plan.send(t, m);
    safety.step(t);
    t += 0.025;
    return safety.cause();
  }
};

TEST_F(SafetyAlone, KeepsTheMpcThroughTwoFailuresAndTakesOverAtTheThird) {
  EXPECT_EQ(tick(0.0, 0.0), TakeOver::kNone);
  EXPECT_EQ(tick(0.0, 0.0, 1), TakeOver::kNone);
  EXPECT_EQ(tick(0.0, 0.0, 2), TakeOver::kNone);
  EXPECT_FALSE(targets.receive(t)->emergency);
  EXPECT_EQ(tick(0.0, 0.0, 3), TakeOver::kMpcFailures);
  EXPECT_TRUE(targets.receive(t)->emergency);
  EXPECT_EQ(tick(0.0, 0.0), TakeOver::kMpcFailures) << "a take-over holds";
}

TEST_F(SafetyAlone, JudgesPlansAgainstTheRealEdgesOnlyFromAPoseInsideTheTrack) {
  const double w = track->widthLeft(5.0);
  // the body (0.7 m half width) 0.2 m past the edge: within the tolerance of 0.3 m
  EXPECT_EQ(tick(0.0, w - 0.5), TakeOver::kNone);
  // from inside, a plan 0.5 m past the edge
  EXPECT_EQ(tick(0.0, w - 0.2), TakeOver::kPlanLeavesTrack);
}

// (its own run: a car moved from the centre line to outside the track from one tick to the next
// is an estimate that jumped)
TEST_F(SafetyAlone, DoesNotJudgePlansFromAPoseOutsideTheTrack) {
  const double w = track->widthLeft(5.0);
  // from outside the track any plan back starts past the edge: not a reason to stop
  EXPECT_EQ(tick(w + 1.0, w + 1.0), TakeOver::kNone);
  EXPECT_EQ(tick(w + 1.0 + 0.01, w + 1.0), TakeOver::kNone);
}

TEST(EmergencySettingsFile, ShippedTriggersAreFiniteAndConsistentWithTheMpc) {
  const planning::MpcSettings mpc = planning::loadMpcSettings(kMpcFile);
  const planning::EmergencySettings e = planning::loadEmergencySettings(kMpcFile, mpc.reinit_after_failures);
  EXPECT_LE(e.failed_ticks, mpc.reinit_after_failures);
  EXPECT_LT(e.predicted_excess_m, 1.0);
  EXPECT_GT(e.predicted_stages, 0);
}

/// The bundled file with one edit, written to this process's temporary directory (each call over
/// the last).
std::string editedMpcFile(const std::string& from, const std::string& to) {
  std::ifstream in(kMpcFile);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  static const codrive::test::TempDir dir("emergency_settings");
  return dir.write("mpc_emergency.yaml", text);
}

void expectInputError(const std::string& path, const std::string& word, const std::string& line_of) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find(line_of), '\n'));
  try {
    planning::loadEmergencySettings(path, 3);
    FAIL() << "accepted; expected an error about " << word;
  } catch (const InputError& err) {
    EXPECT_NE(err.message().find(word), std::string::npos) << err.message();
    EXPECT_EQ(err.file(), path);
    EXPECT_EQ(err.line(), line) << err.message();
  }
}

TEST(EmergencySettingsFile, UnknownDuplicateMissingAndInconsistentKeys) {
  expectInputError(editedMpcFile("  decel_mps2:", "  brake_mps2: 3.0\n  decel_mps2:"), "emergency.brake_mps2",
                   "brake_mps2");
  expectInputError(editedMpcFile("  decel_mps2:", "  horizon_s: 2.0\n  decel_mps2:"), "duplicate", "horizon_s: 1.5");
  expectInputError(editedMpcFile("  gain_mu_1: 0.8", ""), "emergency.gain_mu_1", "emergency:");
  expectInputError(editedMpcFile("failed_ticks_1: 3", "failed_ticks_1: 4"), "reinit_after_failures",
                   "failed_ticks_1");
  expectInputError(editedMpcFile("predicted_excess_m: 0.3", "predicted_excess_m: 1e9"), "predicted_excess_m",
                   "predicted_excess_m");
}

TEST(EmergencyPlanner, BrakesWithinTheGripToStandstillAlongTheCentreLine) {
  const track::ReferencePath track =
      track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv", {});
  const model::VehicleParams& p = codrive::testing::bundledVehicle();
  planning::EmergencySettings c = bundledEmergency();
  c.horizon_s = 5.0;  // long enough to stand
  const TargetTrajectory t = planning::EmergencyPlanner(p, c).plan(2.0, track, 10.0, 0.5, 0.05, 15.0);
  ASSERT_GT(t.size(), 100u);
  EXPECT_DOUBLE_EQ(t.t_s.front(), 2.0);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double ay = t.vx_mps[k] * t.r_radps[k];
    EXPECT_LE(std::hypot(t.ax_mps2[k], ay), c.grip_mps2 + 1e-9) << k;
    EXPECT_LE(t.ax_mps2[k], 0.0) << "never accelerates";
    EXPECT_GE(t.vx_mps[k], 0.0) << "never reverses";
  }
  EXPECT_LT(t.vx_mps.back(), 0.05);
  EXPECT_NEAR(t.ax_mps2.front(), -c.decel_mps2, 3.0);
}

TEST(EmergencyPlanner, BrakesForTheCornerAheadNotJustTheStraight) {
  // the default circuit's first hairpin (from s = 29 m) seen from 17 m/s at s = 22 m: a firm 8 m/s^2
  // stop would reach it too fast for the lateral limit
  const track::ReferencePath track =
      track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv", {});
  const model::VehicleParams& p = codrive::testing::bundledVehicle();
  planning::EmergencySettings c = bundledEmergency();
  std::vector<track::FrenetPose> poses;
  const TargetTrajectory t = planning::EmergencyPlanner(p, c).plan(0.0, track, 22.0, 0.0, 0.0, 17.0, &poses);
  ASSERT_EQ(poses.size(), t.size());
  EXPECT_LT(t.ax_mps2.front(), -c.decel_mps2 - 0.2) << "harder than on a straight";
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double kappa = std::abs(track.curvature(poses[k].s_m));
    EXPECT_LE(t.vx_mps[k] * t.vx_mps[k] * kappa, c.lateral_accel_mps2 + 1.0) << "corner at s = " << poses[k].s_m;
    EXPECT_LE(std::hypot(t.ax_mps2[k], t.vx_mps[k] * t.r_radps[k]), c.grip_mps2 + 1e-9) << k;
  }
}

}  // namespace
}  // namespace codrive::sim
