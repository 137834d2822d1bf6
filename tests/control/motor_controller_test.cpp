// Motor controller with traction control: pass-through inside the slip band, torque cut on spin
// and lock, standstill, and a launch of one wheel with a Magic Formula tyre.
#include <gtest/gtest.h>

#include <cmath>

#include "control/motor_controller.hpp"
#include "control/wheel_geometry.hpp"
#include "core/error.hpp"
#include "support/bundled_llc.hpp"

namespace codrive::control {
namespace {

/// The bundled traction control tuning on one of the paper's wheel-hub motors (375 N m, on the
/// plant's 0.231 m wheels): the numbers below are written for them.
MotorControllerParams defaults() {
  MotorControllerParams p = testing::bundledLlcConfig().motor;
  p.torque_max_nm = 375.0;
  p.wheel_radius_m = 0.231;
  return p;
}

WheelArray uniform(double v) { return WheelArray{v, v, v, v}; }

TEST(MotorController, PassesTorqueThroughInsideTheSlipBand) {
  MotorController mc(defaults());
  const double v = 10.0;
  const double omega = v * 1.05 / 0.231;  // slip 0.05
  const WheelArray request{100.0, -50.0, 375.0, 0.0};
  for (int k = 0; k < 100; ++k) {
    const WheelArray out = mc.step(request, uniform(omega), uniform(v), 1e-3);
    for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(out[i], request[i]);
  }
  EXPECT_NEAR(mc.status().slip_ratio_1[0], 0.05, 1e-12);
}

TEST(MotorController, ClampsToTheTorqueLimit) {
  MotorController mc(defaults());
  const WheelArray out = mc.step(uniform(1000.0), uniform(10.0 / 0.231), uniform(10.0), 1e-3);
  for (double t : out) EXPECT_DOUBLE_EQ(t, 375.0);
}

TEST(MotorController, CutsDriveTorqueWhenAWheelSpinsUp) {
  MotorController mc(defaults());
  const double v = 10.0;
  const double omega_spin = v * 1.30 / 0.231;  // slip 0.30, band edge 0.12
  const WheelArray omega{omega_spin, v / 0.231, v / 0.231, v / 0.231};
  WheelArray out{};
  double previous = 300.0;
  for (int k = 0; k < 20; ++k) {
    out = mc.step(uniform(300.0), omega, uniform(v), 1e-3);
    EXPECT_LE(out[kFL], previous + 1e-12);  // keeps cutting while the wheel stays outside
    previous = out[kFL];
  }
  // Proportional part alone: 200 N m/(m/s) * (0.30 - 0.12) * 10 m/s = 360 N m > request.
  EXPECT_DOUBLE_EQ(out[kFL], 0.0);
  EXPECT_TRUE(mc.status().spin_limited[kFL]);
  for (int i = 1; i < 4; ++i) EXPECT_DOUBLE_EQ(out[i], 300.0);
  EXPECT_NEAR(mc.status().slip_ratio_1[kFL], 0.30, 1e-12);
}

TEST(MotorController, SmallSpinExcessCutsProportionallyThenIntegrates) {
  MotorController mc(defaults());
  const double v = 10.0;
  const double omega = v * 1.13 / 0.231;  // 0.01 above the band: 0.1 m/s excess
  const WheelArray first = mc.step(uniform(300.0), uniform(omega), uniform(v), 1e-3);
  // P: 200 * 0.1 = 20 N m; I after one ms: 4000 * 0.1 * 1e-3 = 0.4 N m.
  EXPECT_NEAR(first[0], 300.0 - 20.0 - 0.4, 1e-9);
  WheelArray later{};
  for (int k = 0; k < 99; ++k) later = mc.step(uniform(300.0), uniform(omega), uniform(v), 1e-3);
  EXPECT_NEAR(later[0], 300.0 - 20.0 - 40.0, 1e-6);  // 100 ms of integration
}

TEST(MotorController, CutsBrakingTorqueWhenAWheelLocks) {
  MotorController mc(defaults());
  const double v = 15.0;
  const WheelArray omega{v / 0.231, v / 0.231, 0.5 * v / 0.231, v / 0.231};  // RL slip -0.5
  WheelArray out{};
  for (int k = 0; k < 10; ++k) out = mc.step(uniform(-300.0), omega, uniform(v), 1e-3);
  EXPECT_DOUBLE_EQ(out[kRL], 0.0);  // braking released, never turned into drive
  EXPECT_TRUE(mc.status().lock_limited[kRL]);
  EXPECT_DOUBLE_EQ(out[kFL], -300.0);
}

TEST(MotorController, RecoversSmoothlyWhenTheWheelReturnsIntoTheBand) {
  MotorController mc(defaults());
  const double v = 10.0;
  for (int k = 0; k < 50; ++k) mc.step(uniform(300.0), uniform(v * 1.2 / 0.231), uniform(v), 1e-3);
  double previous = mc.step(uniform(300.0), uniform(v / 0.231), uniform(v), 1e-3)[0];
  for (int k = 0; k < 2000; ++k) {
    const double now = mc.step(uniform(300.0), uniform(v / 0.231), uniform(v), 1e-3)[0];
    EXPECT_GE(now, previous - 1e-12);                // monotone recovery, no chatter
    EXPECT_LE(now - previous, 4000.0 * 1.2 * 1e-3 + 1e-9);  // bounded by the integral rate
    previous = now;
  }
  EXPECT_DOUBLE_EQ(previous, 300.0);
}

TEST(MotorController, IsWellDefinedAtStandstill) {
  MotorController mc(defaults());
  // At rest: slip 0, request passes through.
  WheelArray out = mc.step(uniform(200.0), uniform(0.0), uniform(0.0), 1e-3);
  for (double t : out) EXPECT_DOUBLE_EQ(t, 200.0);
  EXPECT_DOUBLE_EQ(mc.status().slip_ratio_1[0], 0.0);
  // Wheel turning while the car stands: band is +-0.12 m/s surface speed (v_min = 1 m/s).
  const double omega = 0.5 / 0.231;
  out = mc.step(uniform(200.0), uniform(omega), uniform(0.0), 1e-3);
  EXPECT_NEAR(mc.status().slip_ratio_1[0], 0.5, 1e-12);
  for (double t : out) {
    EXPECT_TRUE(std::isfinite(t));
    EXPECT_LT(t, 200.0);
  }
}

TEST(MotorController, ZeroesAWheelWithNonFiniteInputAndSurvives) {
  MotorController mc(defaults());
  const WheelArray omega{NAN, 10.0, 10.0, 10.0};
  const WheelArray out = mc.step(uniform(100.0), omega, uniform(2.31), 1e-3);
  EXPECT_DOUBLE_EQ(out[0], 0.0);
  EXPECT_TRUE(mc.status().invalid_input[0]);
  EXPECT_DOUBLE_EQ(out[1], 100.0);
}

TEST(MotorController, TractionControlOffPassesEverything) {
  MotorControllerParams p = defaults();
  p.traction_control = false;
  MotorController mc(p);
  const WheelArray out = mc.step(uniform(300.0), uniform(100.0), uniform(1.0), 1e-3);
  for (double t : out) EXPECT_DOUBLE_EQ(t, 300.0);
}

TEST(MotorController, RejectsBadParameters) {
  MotorControllerParams p = defaults();
  p.slip_ratio_min_1 = 0.1;
  EXPECT_THROW(MotorController{p}, InputError);
  p = defaults();
  p.wheel_radius_m = NAN;
  EXPECT_THROW(MotorController{p}, InputError);
}

/// One wheel carrying a quarter of the car, Magic Formula longitudinal tyre.
struct QuarterCarLaunch {
  double max_slip = 0.0;
  double time_to_27_8_mps_s = -1.0;
};

QuarterCarLaunch launch(bool traction_control) {
  MotorControllerParams p = defaults();
  p.traction_control = traction_control;
  MotorController mc(p);
  const double mass_kg = 220.0 / 4.0;  // quarter of chassis incl. wheel equivalent mass
  const double fz_n = 190.0 * 9.81 / 4.0;
  const double inertia = 0.4, radius = 0.231;
  const double b = 12.56, c = 1.38, d = 1.6, e = -0.58;
  double v = 0.0, omega = 0.0, t = 0.0;
  const double dt_sim = 1e-4;
  QuarterCarLaunch result;
  WheelArray torque{};
  for (int k = 0; t < 3.0; ++k, t += dt_sim) {
    if (k % 10 == 0) torque = mc.step(uniform(375.0), uniform(omega), uniform(v), 1e-3);
    const double slip = (omega * radius - v) / std::max(std::abs(v), 0.5);
    const double bx = b * slip;
    const double fx = fz_n * d * std::sin(c * std::atan(bx - e * (bx - std::atan(bx))));
    omega += dt_sim * (torque[0] - fx * radius) / inertia;
    v += dt_sim * fx / mass_kg;
    if (v > 2.0) result.max_slip = std::max(result.max_slip, slip);
    if (result.time_to_27_8_mps_s < 0.0 && v >= 100.0 / 3.6) result.time_to_27_8_mps_s = t;
  }
  return result;
}

TEST(MotorController, LaunchKeepsSlipNearTheBandAndAccelerates) {
  const QuarterCarLaunch off = launch(false);
  const QuarterCarLaunch on = launch(true);
  // 375 N m on a 466 N wheel load exceeds the grip: without traction control the wheel runs away.
  EXPECT_GT(off.max_slip, 1.0);
  EXPECT_LT(on.max_slip, 0.20);
  ASSERT_GT(on.time_to_27_8_mps_s, 0.0);
  // Grip-limited 0-100 km/h of this quarter car is about 27.8 / (1.6 * 9.81 * 190 / 220) = 2.05 s.
  EXPECT_LT(on.time_to_27_8_mps_s, 2.4);
  std::printf("quarter-car launch: TC on 0-100 km/h %.3f s, max slip %.3f; TC off max slip %.3f, "
              "0-100 %.3f s\n",
              on.time_to_27_8_mps_s, on.max_slip, off.max_slip, off.time_to_27_8_mps_s);
}

TEST(WheelGroundSpeeds, RigidBodyAndSteeredFrontWheels) {
  const WheelGeometry g{0.765, 0.765, 1.2};
  // Pure forward motion: every wheel sees vx (front ones times cos delta).
  WheelArray v = wheelGroundSpeeds(10.0, 0.0, 0.0, 0.0, g);
  for (double s : v) EXPECT_DOUBLE_EQ(s, 10.0);
  // Yaw at rest: left wheels move backwards, right wheels forwards.
  v = wheelGroundSpeeds(0.0, 0.0, 1.0, 0.0, g);
  EXPECT_DOUBLE_EQ(v[kRL], -0.6);
  EXPECT_DOUBLE_EQ(v[kRR], 0.6);
  // Steered front wheel: projection on its heading.
  const double delta = 0.3, vx = 10.0, vy = 0.5, r = 0.4;
  v = wheelGroundSpeeds(vx, vy, r, delta, g);
  EXPECT_NEAR(v[kFL], (vx - r * 0.6) * std::cos(delta) + (vy + r * 0.765) * std::sin(delta), 1e-12);
  EXPECT_NEAR(v[kFR], (vx + r * 0.6) * std::cos(delta) + (vy + r * 0.765) * std::sin(delta), 1e-12);
  EXPECT_NEAR(v[kRR], vx + r * 0.6, 1e-12);
}

}  // namespace
}  // namespace codrive::control
