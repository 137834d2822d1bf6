#include <gtest/gtest.h>

#include <cmath>

#include "sim/car/delay_line.hpp"
#include "sim/car/powertrain.hpp"
#include "sim/car/steering_actuator.hpp"
#include "support/sim_test_util.hpp"

namespace codrive::sim {
namespace {

TEST(DelayLine, ReturnsTheSampleExactlyOneDelayOld) {
  DelayLine<int> line(0.005, 1e-3, -1);
  for (int k = 0; k < 20; ++k) {
    line.push(k * 1e-3, k);
    EXPECT_EQ(line.output(), k >= 5 ? k - 5 : -1) << k;
  }
}

TEST(DelayLine, ZeroDelayPassesThrough) {
  DelayLine<double> line(0.0, 1e-3, 0.0);
  line.push(0.0, 3.0);
  EXPECT_EQ(line.output(), 3.0);
}

TEST(SteeringActuator, RateLimitAndSettlingWithoutDeadTime) {
  const SteeringParams& p = test::defaultCar().steering;
  SteeringActuator steer(p);
  steer.reset(0.0);
  const double dt = 1e-3;
  double max_rate = 0.0;
  for (int k = 0; k < 2000; ++k) {
    steer.step(0.3, dt);
    // the dead time is the link's (closed loop), not the actuator's: it moves at once
    if (k == 0) {
      EXPECT_GT(steer.reference_rad(), 0.0);
    }
    max_rate = std::max(max_rate, std::abs(steer.rate_radps()));
  }
  EXPECT_LE(max_rate, p.rate_max_radps * 1.05);
  EXPECT_GE(max_rate, p.rate_max_radps * 0.9);  // the rate limit is what binds on a 0.3 rad step
  EXPECT_NEAR(steer.angle_rad(), 0.3, 1e-4);
  EXPECT_NEAR(steer.rate_radps(), 0.0, 1e-3);
}

TEST(SteeringActuator, StopsAtTheEndStops) {
  const SteeringParams& p = test::defaultCar().steering;
  SteeringActuator steer(p);
  for (int k = 0; k < 3000; ++k) steer.step(5.0, 1e-3);
  EXPECT_NEAR(steer.angle_rad(), p.angle_max_rad, 1e-9);
}

TEST(Powertrain, TorqueAndPowerLimits) {
  const CarParams& c = test::defaultCar();
  Powertrain pt(c.powertrain, c.brakes);
  EXPECT_DOUBLE_EQ(pt.torqueLimit_nm(0.0), 375.0);
  EXPECT_DOUBLE_EQ(pt.torqueLimit_nm(100.0), 375.0);  // below base speed 38400 / 375 = 102.4
  EXPECT_NEAR(pt.torqueLimit_nm(150.0) * 150.0, 38400.0, 1e-9);  // field weakening
  EXPECT_EQ(pt.torqueLimit_nm(c.powertrain.wheel_speed_max_radps), 0.0);
  EXPECT_DOUBLE_EQ(pt.limitTorque_nm(1000.0, 10.0), 375.0);
  EXPECT_DOUBLE_EQ(pt.limitTorque_nm(-1000.0, 10.0), -375.0);
  EXPECT_EQ(pt.limitTorque_nm(-300.0, 0.0), 0.0);   // no regenerative torque at standstill
  EXPECT_EQ(pt.limitTorque_nm(-300.0, -5.0), 0.0);  // ... nor one that would drive backwards
}

TEST(Powertrain, FirstOrderResponseAndBatteryLimit) {
  const CarParams& c = test::defaultCar();
  Powertrain pt(c.powertrain, c.brakes);
  ActuatorCommand cmd;
  cmd.torque_nm.fill(375.0);
  const WheelArray slow{10.0, 10.0, 10.0, 10.0};
  pt.step(cmd, slow, 1e-3);
  const double tau = c.powertrain.torque_time_constant_s;
  EXPECT_NEAR(pt.motorTorque_nm()[0], 375.0 * (1.0 - std::exp(-1e-3 / tau)), 1e-9);
  for (int k = 0; k < 200; ++k) pt.step(cmd, slow, 1e-3);
  EXPECT_NEAR(pt.motorTorque_nm()[0], 375.0, 1e-6);
  // At 90 rad/s four motors at full torque would draw 135 kW: the battery allows 80 kW.
  const WheelArray fast{90.0, 90.0, 90.0, 90.0};
  for (int k = 0; k < 200; ++k) pt.step(cmd, fast, 1e-3);
  double power_w = 0.0;
  for (int i = 0; i < 4; ++i) power_w += pt.motorTorque_nm()[i] * fast[i];
  EXPECT_NEAR(power_w, c.powertrain.battery_power_max_w, 1.0);
}

TEST(Powertrain, HydraulicBrakesFollowTheBiasOnlyWhenFitted) {
  CarParams c = test::defaultCar();
  ActuatorCommand cmd;
  cmd.brake_pressure_pa = 5e6;
  const WheelArray omega{50.0, 50.0, 50.0, 50.0};
  {
    Powertrain regen_only(c.powertrain, c.brakes);
    for (int k = 0; k < 500; ++k) regen_only.step(cmd, omega, 1e-3);
    EXPECT_EQ(regen_only.brakeTorque_nm()[0], 0.0);
  }
  c.powertrain.hydraulic_brakes = true;
  Powertrain hydraulic(c.powertrain, c.brakes);
  for (int k = 0; k < 500; ++k) hydraulic.step(cmd, omega, 1e-3);
  const double total = 5e6 * c.brakes.torque_per_pressure_nm_per_pa;
  EXPECT_NEAR(hydraulic.brakeTorque_nm()[kFL], 0.5 * c.brakes.bias_front_1 * total, 1e-3);
  EXPECT_NEAR(hydraulic.brakeTorque_nm()[kRR], 0.5 * (1.0 - c.brakes.bias_front_1) * total, 1e-3);
}

}  // namespace
}  // namespace codrive::sim
