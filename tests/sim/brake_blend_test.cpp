// The brake blend: regeneration within the accumulator's net charge power, the friction brakes
// taking the rest of each wheel's braking torque with the hydraulic lag, nothing changed below
// the limit, and a braking car that keeps its deceleration.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/car/brake_blend.hpp"
#include "sim/car/car.hpp"
#include "sim/car/powertrain.hpp"
#include "support/sim_test_util.hpp"

namespace codrive::sim {
namespace {

double netChargePower_w(const WheelArray& torque_nm, const WheelArray& omega_radps) {
  double p = 0.0;
  for (int i = 0; i < 4; ++i) p -= torque_nm[i] * omega_radps[i];
  return p;
}

TEST(BrakeBlend, RegenShareHoldsTheNetChargePowerAtTheLimit) {
  const WheelArray omega{100.0, 100.0, 100.0, 100.0};
  // 4 x 300 N m x 100 rad/s = 120 kW of regeneration against a 40 kW accumulator
  EXPECT_DOUBLE_EQ(regenShare({-300.0, -300.0, -300.0, -300.0}, omega, 40e3), 1.0 / 3.0);
  EXPECT_EQ(regenShare({-100.0, -100.0, -100.0, -100.0}, omega, 40e3), 1.0);  // 40 kW: within
  // torque vectoring: what the driving wheels draw counts against the regeneration (the bus)
  const WheelArray split{100.0, -300.0, 100.0, -300.0};
  const double share = regenShare(split, omega, 10e3);
  EXPECT_NEAR(share, (10e3 + 20e3) / 60e3, 1e-12);
  const WheelArray limited{100.0, -300.0 * share, 100.0, -300.0 * share};
  EXPECT_NEAR(netChargePower_w(limited, omega), 10e3, 1e-6);
  EXPECT_EQ(regenShare(split, omega, 40e3), 1.0);  // net 40 kW
  EXPECT_EQ(regenShare({0.0, 0.0, 0.0, 0.0}, omega, 0.0), 1.0);
}

TEST(BrakeBlend, TheFrictionBrakesTakeWhatTheAccumulatorRefusesWithTheHydraulicLag) {
  const CarParams& c = test::defaultCar();
  ASSERT_DOUBLE_EQ(c.powertrain.charge_power_max_w, 40e3);
  Powertrain pt(c.powertrain, c.brakes);
  ActuatorCommand cmd;
  cmd.torque_nm.fill(-300.0);
  const WheelArray omega{80.0, 80.0, 80.0, 80.0};  // 96 kW requested
  const double tau = c.brakes.time_constant_s;
  const int steps_per_tau = static_cast<int>(std::lround(tau / 1e-3));
  double friction_at_tau = 0.0;
  for (int k = 1; k <= 20 * steps_per_tau; ++k) {
    pt.step(cmd, omega, 1e-3);
    EXPECT_LE(netChargePower_w(pt.motorTorque_nm(), omega), 40e3 * (1.0 + 1e-12)) << k;
    if (k == steps_per_tau) friction_at_tau = pt.brakeTorque_nm()[kFL];
  }
  // settled: the motors regenerate 40 kW, each caliper adds the rest of the 300 N m
  const double motor_nm = -40e3 / (4.0 * 80.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(pt.motorTorque_nm()[i], motor_nm, 1e-6) << i;
    EXPECT_NEAR(pt.brakeTorque_nm()[i], 300.0 + motor_nm, 1e-6) << i;
    EXPECT_NEAR(pt.blendTorque_nm()[i], pt.brakeTorque_nm()[i], 1e-12) << i;
    EXPECT_NEAR(wheelTorque_nm(pt.motorTorque_nm(), pt.brakeTorque_nm(), omega)[i], -300.0, 1e-6) << i;
  }
  // after one hydraulic time constant about 1 - 1/e of it (behind the motors' 5 ms as well)
  EXPECT_GT(friction_at_tau, 0.45 * (300.0 + motor_nm));
  EXPECT_LT(friction_at_tau, 0.64 * (300.0 + motor_nm));
}

TEST(BrakeBlend, BelowTheChargeLimitNothingChanges) {
  CarParams wide = test::defaultCar();
  wide.powertrain.charge_power_max_w = 4e7;  // the loader's largest: above any braking here
  Powertrain bundled(test::defaultCar().powertrain, test::defaultCar().brakes);
  Powertrain unlimited(wide.powertrain, wide.brakes);
  const WheelArray omega{50.0, 52.0, 49.0, 51.0};
  for (int k = 0; k < 400; ++k) {
    ActuatorCommand cmd;
    for (int i = 0; i < 4; ++i) cmd.torque_nm[i] = 150.0 * std::sin(0.02 * k + i);  // <= 31 kW of regeneration
    bundled.step(cmd, omega, 1e-3);
    unlimited.step(cmd, omega, 1e-3);
    for (int i = 0; i < 4; ++i) {
      ASSERT_EQ(bundled.motorTorque_nm()[i], unlimited.motorTorque_nm()[i]) << k;
      ASSERT_EQ(bundled.brakeTorque_nm()[i], 0.0) << k;
      ASSERT_EQ(unlimited.brakeTorque_nm()[i], 0.0) << k;
    }
  }
}

/// Speed and distance after braking straight from 25 m/s with -120 N m a wheel for 1.5 s.
struct Stop {
  double vx_mps, x_m, max_charge_w, max_brake_nm;
};
Stop brakeStraight(double charge_power_max_w) {
  CarParams p = test::defaultCar();
  p.powertrain.charge_power_max_w = charge_power_max_w;
  Car car(p);
  car.reset(0.0, 0.0, 0.0, 25.0);
  ActuatorCommand cmd;
  cmd.torque_nm.fill(-120.0);  // 11 m/s^2, 50 kW at the start
  Stop s{0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 1500; ++k) {
    car.step(cmd);
    s.max_charge_w = std::max(s.max_charge_w, netChargePower_w(car.state().motor_torque_nm, car.state().omega_radps));
    s.max_brake_nm = std::max(s.max_brake_nm, car.state().brake_torque_nm[kFL]);
  }
  s.vx_mps = car.state().vx_mps;
  s.x_m = car.state().x_m;
  return s;
}

TEST(BrakeBlend, ABrakingCarKeepsItsDecelerationBeyondTheChargeLimit) {
  const Stop blended = brakeStraight(40e3), regen_only = brakeStraight(4e7);
  EXPECT_GT(regen_only.max_charge_w, 45e3);
  EXPECT_EQ(regen_only.max_brake_nm, 0.0);
  EXPECT_LE(blended.max_charge_w, 40e3 * 1.01);  // the wheels slow a little within a step
  EXPECT_GT(blended.max_brake_nm, 15.0);         // the calipers took part (21 N m a wheel at most)
  // the same stop, up to the hydraulics' 30 ms on the refused part
  EXPECT_NEAR(blended.vx_mps, regen_only.vx_mps, 0.02);
  EXPECT_NEAR(blended.x_m, regen_only.x_m, 0.05);
  EXPECT_LT(regen_only.vx_mps, 10.0);
}

}  // namespace
}  // namespace codrive::sim
