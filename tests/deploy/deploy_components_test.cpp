// The car's side and the computer's side of the actuator command, and the mission, each on its
// own over plain links: the profiles (per wheel, per axle, speed), the car's failsafe when the
// commands stop, the laps counted from the plans, and the stops the mission asks for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "deploy/actuator_output.hpp"
#include "deploy/car_actuators.hpp"
#include "deploy/mission_component.hpp"
#include "loop/link.hpp"
#include "planning/emergency_settings.hpp"
#include "planning/mpc_settings.hpp"
#include "support/bundled_vehicle.hpp"
#include "support/sim_test_util.hpp"
#include "track/reference_path.hpp"

namespace codrive::deploy {
namespace {

struct CarSide : ::testing::Test {
  sim::Link<sim::ActuatorsMessage> commands{0.0, 4};
  sim::Link<VehicleState> sensors{0.0, 2};
  sim::Link<sim::TorqueMessage> torque{0.0, 4};
  const sim::CarParams& car = sim::test::defaultCar();
  CarActuators actuators{car, 0.1, {commands, sensors, torque}};

  WheelArray stepAt(double t_s) {
    actuators.step(t_s);
    return torque.receive(t_s)->torque_nm;
  }
};

TEST_F(CarSide, TakesWheelTorquesAsTheyAreAndSplitsAxleTorquesEqually) {
  sim::ActuatorsMessage m;
  m.wheel_torque_nm = {10.0, 20.0, 30.0, 40.0};
  commands.send(0.0, m);
  EXPECT_EQ(stepAt(0.0), (WheelArray{10.0, 20.0, 30.0, 40.0}));
  m.profile = sim::ActuatorProfile::kAxleTorques;
  m.axle_torque_nm = {30.0, 70.0};
  commands.send(0.001, m);
  EXPECT_EQ(stepAt(0.001), (WheelArray{15.0, 15.0, 35.0, 35.0}));
}

TEST_F(CarSide, ClosesASpeedErrorWithItsOwnSpeedControl) {
  sim::ActuatorsMessage m;
  m.profile = sim::ActuatorProfile::kAckermann;
  m.speed_mps = 12.0;
  VehicleState x;  // the car's own controller knows its wheel speeds
  x.omega_radps.fill(10.0 / car.wheels.radius_m);
  sensors.send(0.0, x);
  commands.send(0.0, m);
  const WheelArray slower = stepAt(0.0);
  EXPECT_GT(slower[kFL], 0.0);  // below the asked speed: drive
  EXPECT_EQ(slower[kFL], slower[kRR]);
  x.omega_radps.fill(14.0 / car.wheels.radius_m);
  sensors.send(0.001, x);
  commands.send(0.001, m);
  EXPECT_LT(stepAt(0.001)[kRL], 0.0);  // above it: brake
}

TEST_F(CarSide, BrakesWithFullRegenerationWhenTheCommandsStopAndStaysThere) {
  sim::ActuatorsMessage m;
  m.wheel_torque_nm = {50.0, 50.0, 50.0, 50.0};
  EXPECT_EQ(stepAt(0.0), (WheelArray{}));  // before any command: no torque, no failsafe
  EXPECT_FALSE(actuators.failsafe());
  for (int k = 0; k <= 50; ++k) {
    commands.send(1e-3 * k, m);
    stepAt(1e-3 * k);
  }
  EXPECT_FALSE(actuators.failsafe());
  for (int k = 51; k <= 200; ++k) stepAt(1e-3 * k);  // 150 ms without a command
  EXPECT_TRUE(actuators.failsafe());
  EXPECT_NEAR(actuators.failsafeSince_s(), 0.151, 1e-9);
  EXPECT_EQ(stepAt(0.2)[kFL], -car.powertrain.motor_torque_max_nm);
  commands.send(0.201, m);  // a computer that comes back does not drive the car again
  EXPECT_EQ(stepAt(0.201)[kRR], -car.powertrain.motor_torque_max_nm);
}

TEST(ActuatorOutput, SendsTheNewestSteeringAndTorquesInTheCarsProfile) {
  sim::Link<sim::SteeringMessage> steering{0.0, 2};
  sim::Link<sim::TorqueMessage> torque{0.0, 2};
  sim::Link<sim::TargetsMessage> targets{0.0, 2};
  sim::Link<sim::ActuatorsMessage> out{0.0, 4};
  ActuatorOutput axle(sim::ActuatorProfile::kAxleTorques, 0.06, {steering, torque, targets, out});
  axle.step(0.0);
  EXPECT_EQ(out.receive(0.0), nullptr) << "nothing commanded, nothing sent";
  steering.send(0.0, {0.0, 0.1});
  torque.send(0.001, {0.001, {1.0, 2.0, 3.0, 5.0}});
  axle.step(0.001);
  const sim::ActuatorsMessage* m = out.receive(0.001);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->profile, sim::ActuatorProfile::kAxleTorques);
  EXPECT_EQ(m->steering_rad, 0.1);
  EXPECT_EQ(m->steering_t_s, 0.0);
  EXPECT_EQ(m->t_s, 0.001);
  EXPECT_EQ(m->axle_torque_nm[0], 3.0);
  EXPECT_EQ(m->axle_torque_nm[1], 8.0);
}

TEST(ActuatorOutput, TakesTheAckermannSpeedFromTheTargetsALeadAhead) {
  TargetTrajectory t;
  t.t_s = {0.0, 0.1, 0.2};
  t.vx_mps = {10.0, 11.0, 12.0};
  t.ax_mps2 = {1.0, 2.0, 3.0};
  double v = 0.0, a = 0.0;
  targetSpeedAt(t, 0.15, v, a);
  EXPECT_NEAR(v, 11.5, 1e-12);
  EXPECT_NEAR(a, 2.5, 1e-12);
  targetSpeedAt(t, 5.0, v, a);  // beyond the plan: its last sample
  EXPECT_EQ(v, 12.0);
  targetSpeedAt(t, -1.0, v, a);
  EXPECT_EQ(v, 10.0);
}

/// The mission beside a real safety layer on the default circuit, fed over its links.
struct Mission : ::testing::Test {
  std::shared_ptr<const track::ReferencePath> track = std::make_shared<const track::ReferencePath>(
      track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv", {}));
  sim::Link<VehicleState> estimate{0.0, 2}, mission_estimate{0.0, 2};
  sim::Link<sim::PlanMessage> plan{0.0, 2}, mission_plan{0.0, 2};
  sim::Link<sim::TargetsMessage> targets{0.0, 2};
  sim::Link<sim::MissionCommandMessage> commands{0.0, 4};
  sim::Link<sim::MissionStateMessage> state{0.0, 16};
  const std::string mpc_file = std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml";
  /// The shipped safety layer, but blind to estimate jumps: the ticks below move the car in steps
  /// of metres, as no estimator would.
  static planning::EmergencySettings emergencyOf(const std::string& mpc_file) {
    planning::EmergencySettings e =
        planning::loadEmergencySettings(mpc_file, planning::loadMpcSettings(mpc_file).reinit_after_failures);
    e.estimate_jump_m = 1e9;
    return e;
  }
  sim::SafetyComponent safety{
      codrive::testing::bundledVehicle(), emergencyOf(mpc_file), track, {1.0, 0.7}, {estimate, plan, targets}};
  MissionComponent mission{2, track->length(), safety, {commands, mission_plan, mission_estimate, state}};

  /// One tick at t_s: the car on the centre line at s_m at speed vx_mps, a plan from there (the
  /// mission, then the safety layer, as on the car's computer).
  void tick(double t_s, double s_m, double vx_mps = 10.0) {
    sim::PlanMessage m;
    m.t_s = t_s;
    m.ok = true;
    m.s_m = s_m;
    for (int k = 0; k <= 40; ++k) {
      m.plan_s_m.push_back(s_m + 0.025 * vx_mps * k);
      m.plan_n_m.push_back(0.0);
      m.plan_mu_rad.push_back(0.0);
      m.targets.t_s.push_back(t_s + 0.025 * k);
      m.targets.vx_mps.push_back(vx_mps);
    }
    m.targets.ax_mps2 = m.targets.r_radps = m.targets.delta_rad = m.targets.ddelta_radps = m.targets.fm_n =
        m.targets.mtv_nm = std::vector<double>(m.targets.t_s.size(), 0.0);
    m.vx_mps = vx_mps;
    mission_plan.send(t_s, m);
    plan.send(t_s, m);
    const Eigen::Vector2d p = track->position(s_m);
    VehicleState x;
    x.t_s = t_s;
    x.x_m = p.x();
    x.y_m = p.y();
    x.psi_rad = track->heading(s_m);
    x.vx_mps = vx_mps;
    mission_estimate.send(t_s, x);
    estimate.send(t_s, x);
    mission.step(t_s);
    safety.step(t_s);
  }
  /// The largest v^2 kappa over a stop's braking distance from s_m at vx_mps (8 m/s^2).
  double stopLateral_mps2(double s_m, double vx_mps) const {
    double worst = 0.0;
    for (double ds = 0.0; ds <= vx_mps * vx_mps / 16.0; ds += 0.5)
      worst = std::max(worst, (vx_mps * vx_mps - 16.0 * ds) * std::abs(track->curvature(s_m + ds)));
    return worst;
  }
};

TEST_F(Mission, CountsLapsAndAsksForTheStopWhenTheyAreDone) {
  const double length = track->length();
  double t = 0.0;
  tick(t += 0.025, length - 0.1);  // seen just behind the start line first: no lap
  for (double s = 0.0; s < length; s += 5.0) tick(t += 0.025, s);
  EXPECT_EQ(mission.laps(), 0);
  tick(t += 0.025, 1.0);  // across the line
  EXPECT_EQ(mission.laps(), 1);
  EXPECT_EQ(safety.cause(), sim::TakeOver::kNone);
  for (double s = 5.0; s < length; s += 5.0) tick(t += 0.025, s);
  tick(t += 0.025, 1.0);
  EXPECT_EQ(mission.laps(), 2);
  EXPECT_EQ(mission.state(), sim::MissionState::kFinished);
  // the car drives on until a stop can follow the track, then stops there
  double s_stop = 1.0;
  for (; safety.cause() == sim::TakeOver::kNone && s_stop < 1.0 + length; s_stop += 1.0) tick(t += 0.025, s_stop, 20.0);
  EXPECT_EQ(safety.cause(), sim::TakeOver::kMissionFinished);
  EXPECT_LE(stopLateral_mps2(s_stop - 1.0, 20.0), 10.0) << "stopped where the stop fits, at s = " << s_stop;
  EXPECT_FALSE(mission.done()) << "done once the car stands";
  for (int k = 0; k < 50; ++k) tick(t += 0.025, s_stop, 0.0);
  EXPECT_TRUE(mission.done());
  EXPECT_EQ(state.lastSent()->state, sim::MissionState::kFinished);
  EXPECT_EQ(state.lastSent()->cause, "mission_finished");
}

TEST_F(Mission, NoFinishingStopIntoACornerAtSpeed) {
  // the tightest corner's entry, at 25 m/s: its stop could not follow the track
  double s_corner = 0.0, kappa_max = 0.0;
  for (double s = 0.0; s < track->length(); s += 0.5)
    if (std::abs(track->curvature(s)) > kappa_max) kappa_max = std::abs(track->curvature(s)), s_corner = s;
  ASSERT_GT(25.0 * 25.0 * kappa_max, 100.0);
  tick(0.025, s_corner - 10.0, 25.0);
  EXPECT_FALSE(safety.stopFitsAhead());
  tick(0.05, s_corner - 9.5, 1.0);  // slow: it fits
  EXPECT_TRUE(safety.stopFitsAhead());
}

TEST_F(Mission, TheEmergencyStopIsAnEmergency) {
  tick(0.025, 3.0);
  EXPECT_EQ(state.lastSent()->state, sim::MissionState::kDriving);
  commands.send(0.03, {0.03, sim::MissionCommand::kStop});
  tick(0.05, 3.5);
  EXPECT_EQ(safety.cause(), sim::TakeOver::kEmergencyStop);
  EXPECT_EQ(mission.state(), sim::MissionState::kEmergency);
  EXPECT_EQ(state.lastSent()->cause, "emergency_stop");
}

}  // namespace
}  // namespace codrive::deploy
