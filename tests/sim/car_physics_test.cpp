#include <gtest/gtest.h>

#include <cmath>

#include "sim/car/car.hpp"
#include "support/sim_test_util.hpp"

namespace codrive::sim {
namespace {

bool allFinite(const Car& car) {
  const CarState& s = car.state();
  bool ok = std::isfinite(s.x_m) && std::isfinite(s.y_m) && std::isfinite(s.psi_rad) &&
            std::isfinite(s.vx_mps) && std::isfinite(s.vy_mps) && std::isfinite(s.r_radps);
  for (int i = 0; i < 4; ++i)
    ok = ok && std::isfinite(s.omega_radps[i]) && std::isfinite(s.fz_n[i]) &&
         std::isfinite(car.outputs().fx_n[i]) && std::isfinite(car.outputs().fy_n[i]);
  return ok;
}

TEST(Car, StandstillWithZeroCommandStaysAtRestFor60s) {
  Car car(test::defaultCar());
  car.reset(3.0, -2.0, 0.7);
  const ActuatorCommand idle;
  for (int k = 0; k < 60000; ++k) {
    car.step(idle);
    ASSERT_TRUE(allFinite(car)) << k;
  }
  EXPECT_NEAR(car.time(), 60.0, 1e-9);
  const CarState& s = car.state();
  EXPECT_EQ(s.x_m, 3.0);
  EXPECT_EQ(s.y_m, -2.0);
  EXPECT_EQ(s.psi_rad, 0.7);
  EXPECT_EQ(s.vx_mps, 0.0);
  EXPECT_EQ(s.vy_mps, 0.0);
  EXPECT_EQ(s.r_radps, 0.0);
  for (double w : s.omega_radps) EXPECT_EQ(w, 0.0);
  // Static loads: weight split by the CoG position.
  double fz_sum = 0.0;
  for (double fz : s.fz_n) fz_sum += fz;
  EXPECT_NEAR(fz_sum, 190.0 * 9.81, 1e-9);
}

TEST(Car, BrakingAtStandstillNeverReverses) {
  CarParams p = test::defaultCar();
  p.powertrain.hydraulic_brakes = true;
  Car car(p);
  car.reset(0.0, 0.0, 0.0, 5.0);
  ActuatorCommand brake;
  brake.brake_pressure_pa = 5e6;
  brake.torque_nm.fill(-200.0);  // regenerative braking on top
  double min_v = 1e9;
  for (int k = 0; k < 5000; ++k) {
    car.step(brake);
    min_v = std::min(min_v, car.state().vx_mps);
    for (double w : car.state().omega_radps) ASSERT_GE(w, 0.0) << k;
  }
  EXPECT_GT(min_v, -1e-3);
  EXPECT_NEAR(car.state().vx_mps, 0.0, 1e-3);
  const double x_stop = car.state().x_m;
  for (int k = 0; k < 2000; ++k) car.step(brake);
  EXPECT_NEAR(car.state().x_m, x_stop, 1e-4);
}

TEST(Car, KineticEnergyIsConservedWithoutTorqueDragOrRollingResistance) {
  CarParams p = test::defaultCar();
  p.aero.drag_coeff_ns2pm2 = 0.0;
  p.aero.rolling_resistance_n = 0.0;
  Car car(p);
  car.reset(0.0, 0.0, 0.3, 20.0);
  const double e0 = car.kineticEnergy_j();
  EXPECT_NEAR(e0, 0.5 * 190.0 * 400.0 + 4 * 0.5 * 0.4 * std::pow(20.0 / 0.231, 2), 1e-6);
  const ActuatorCommand coast;
  for (int k = 0; k < 10000; ++k) car.step(coast);
  EXPECT_NEAR(car.kineticEnergy_j(), e0, 1e-3 * e0);
  // It went straight along its heading for 200 m.
  EXPECT_NEAR(car.state().x_m, 200.0 * std::cos(0.3), 1e-6);
  EXPECT_NEAR(car.state().y_m, 200.0 * std::sin(0.3), 1e-6);
}

TEST(Car, SteeringLeftTurnsLeft) {
  Car car(test::defaultCar());
  car.reset(0.0, 0.0, 0.0, 10.0);
  ActuatorCommand cmd;
  cmd.steering_rad = 0.1;
  cmd.torque_nm.fill(20.0);
  for (int k = 0; k < 2000; ++k) car.step(cmd);
  EXPECT_GT(car.state().r_radps, 0.5);
  EXPECT_GT(car.state().y_m, 1.0);
  EXPECT_GT(car.outputs().ay_mps2, 3.0);
  // Ackermann: the inner (left) front wheel steers more than the outer one.
  EXPECT_GT(car.outputs().wheel_angle_rad[kFL], car.outputs().wheel_angle_rad[kFR]);
  // Lateral load transfer to the outer (right) wheels.
  EXPECT_GT(car.state().fz_n[kFR], car.state().fz_n[kFL]);
  EXPECT_GT(car.state().fz_n[kRR], car.state().fz_n[kRL]);

  Car mirror(test::defaultCar());
  mirror.reset(0.0, 0.0, 0.0, 10.0);
  cmd.steering_rad = -0.1;
  for (int k = 0; k < 2000; ++k) mirror.step(cmd);
  EXPECT_NEAR(mirror.state().r_radps, -car.state().r_radps, 1e-9);
  EXPECT_NEAR(mirror.state().y_m, -car.state().y_m, 1e-9);
}

TEST(Car, DownforceAndLongitudinalLoadTransfer) {
  const CarParams& p = test::defaultCar();
  Car car(p);
  const WheelArray cruise = car.steadyWheelLoads_n(20.0, 0.0, 0.0);
  double sum = 0.0;
  for (double f : cruise) sum += f;
  EXPECT_NEAR(sum, 190.0 * 9.81 + p.aero.lift_coeff_ns2pm2 * 400.0, 1e-9);
  const WheelArray accel = car.steadyWheelLoads_n(20.0, 3000.0, 0.0);
  const double shift = 0.5 * p.chassis.cog_height_m * 3000.0 / p.chassis.wheelbase_m();
  EXPECT_NEAR(accel[kRL] - cruise[kRL], shift, 1e-9);
  EXPECT_NEAR(accel[kFR] - cruise[kFR], -shift, 1e-9);
}

TEST(Car, StandingStartIsSmoothAndStable) {
  Car car(test::defaultCar());
  car.reset(0.0, 0.0, 0.0, 0.0);
  ActuatorCommand cmd;
  cmd.torque_nm.fill(60.0);
  for (int k = 0; k < 3000; ++k) {
    car.step(cmd);
    ASSERT_TRUE(allFinite(car)) << k;
    ASSERT_GE(car.state().vx_mps, 0.0) << k;
  }
  // About 1 kN of drive through four rolling wheels: a ~ 4.5 m/s^2 less the resistances.
  EXPECT_GT(car.state().vx_mps, 10.0);
  EXPECT_LT(car.state().vx_mps, 14.0);
  EXPECT_NEAR(car.state().y_m, 0.0, 1e-9);
  for (double k : car.outputs().slip_ratio_1) EXPECT_LT(std::abs(k), 0.05);
}

TEST(Car, BadStepInputsAreHarmless) {
  Car car(test::defaultCar());
  car.reset(0.0, 0.0, 0.0, 10.0);
  ActuatorCommand cmd;
  cmd.steering_rad = std::nan("");
  cmd.torque_nm = {std::nan(""), INFINITY, 0.0, 0.0};
  car.step(cmd, std::nan(""));
  car.step(cmd, -1.0);
  EXPECT_EQ(car.time(), 0.0);
  for (int k = 0; k < 100; ++k) car.step(cmd);
  EXPECT_TRUE(allFinite(car));
  EXPECT_EQ(car.state().delta_rad, 0.0);
}

TEST(Car, SubstepsAgreeWithSingleSteps) {
  CarParams fine = test::defaultCar();
  fine.integration.substeps_1 = 8;
  Car a(test::defaultCar());
  Car b(fine);
  a.reset(0.0, 0.0, 0.0, 15.0);
  b.reset(0.0, 0.0, 0.0, 15.0);
  ActuatorCommand cmd;
  cmd.torque_nm.fill(100.0);
  for (int k = 0; k < 3000; ++k) {
    cmd.steering_rad = 0.1 * std::sin(2.0 * k * 1e-3);
    a.step(cmd);
    b.step(cmd);
  }
  EXPECT_NEAR(a.state().vx_mps, b.state().vx_mps, 0.01);
  EXPECT_NEAR(a.state().x_m, b.state().x_m, 0.05);
  EXPECT_NEAR(a.state().y_m, b.state().y_m, 0.05);
}

}  // namespace
}  // namespace codrive::sim
