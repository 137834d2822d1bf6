#include <gtest/gtest.h>

#include <cmath>

#include "control/motor_controller.hpp"
#include "sim/car/maneuvers.hpp"
#include "sim_test_util.hpp"
#include "support/bundled_llc.hpp"

namespace codrive::sim {
namespace {

constexpr double kPaper0To100_s = 2.1;

/// The bundled car with sensors that see the truth at once (no noise, no latency): the plant and
/// its traction control or circle driver alone.
CarParams withIdealSensors(CarParams car) {
  car.sensors.noise_enabled = false;
  car.delays.sensors_s = 0.0;
  car.delays.sensors_unstamped_s = 0.0;
  return car;
}

TEST(Maneuvers, LaunchWithoutTractionControl) {
  const LaunchResult r = runLaunch(test::defaultCar());
  ASSERT_TRUE(r.reached_100_kmh);
  EXPECT_NEAR(r.time_0_100_kmh_s, kPaper0To100_s, 0.15 * kPaper0To100_s);
  // The wheels spin up; the motor and battery power limits bound the spin (no runaway).
  EXPECT_GT(r.max_slip_ratio_1, 1.0);
  EXPECT_LT(r.max_slip_ratio_1, 15.0);
  // s = v^2 / (2 a_mean): about 28 m for 100 km/h in about 2 s.
  EXPECT_NEAR(r.distance_m, 0.5 * (100 / 3.6) * r.time_0_100_kmh_s, 0.25 * r.distance_m);
}

TEST(Maneuvers, LaunchWithTractionControl) {
  const CarParams car = withIdealSensors(test::defaultCar());
  control::MotorControllerParams mp = codrive::testing::bundledLlcConfig().motor;  // as codrive maneuver
  mp.traction_control = true;
  mp.torque_max_nm = car.powertrain.motor_torque_max_nm;
  mp.wheel_radius_m = car.wheels.radius_m;
  control::MotorController tc(mp);
  const LaunchResult r = runLaunch(
      car, [&tc](const WheelArray& request, const WheelArray& omega, const WheelArray& ground,
                 double dt) { return tc.step(request, omega, ground, dt); });
  ASSERT_TRUE(r.reached_100_kmh);
  EXPECT_NEAR(r.time_0_100_kmh_s, kPaper0To100_s, 0.15 * kPaper0To100_s);
  // and inside what a four-wheel-drive Formula Student car does
  EXPECT_GE(r.time_0_100_kmh_s, 1.8);
  EXPECT_LE(r.time_0_100_kmh_s, 2.5);
  // Slip held near the controller's band once rolling; a short spin-up at the very start.
  EXPECT_LT(r.max_slip_ratio_moving_1, mp.slip_ratio_max_1 + 0.05);
  EXPECT_LT(r.max_slip_ratio_1, 2.0);
  // Traction control is faster than spinning the wheels.
  EXPECT_LT(r.time_0_100_kmh_s, runLaunch(car).time_0_100_kmh_s);
}

TEST(Maneuvers, SkidpadReachesTheTyreLimit) {
  const CarParams car = withIdealSensors(test::defaultCar());
  const SkidpadResult r = runSkidpad(car);
  EXPECT_NEAR(r.radius_m, r.target_radius_m, 0.3);
  EXPECT_LT(r.max_lateral_error_m, 0.5);
  EXPECT_GT(r.steady_ay_mps2, 20.0);
  // Steady state: the centripetal acceleration is the tyres' lateral force over the mass.
  EXPECT_NEAR(r.steady_ay_mps2, r.tyre_fy_over_mass_mps2, 0.01 * r.tyre_fy_over_mass_mps2);
  EXPECT_NEAR(r.path_ay_mps2, r.tyre_fy_over_mass_mps2, 0.01 * r.tyre_fy_over_mass_mps2);
  // Below the point-mass bound mu (g + C_l v^2 / m) with mu = 1.6.
  const double v = r.speed_mps;
  const double bound = 1.6 * (9.81 + car.aero.lift_coeff_ns2pm2 * v * v / car.chassis.mass_kg);
  EXPECT_LT(r.steady_ay_mps2, bound);
  EXPECT_GT(r.steady_ay_mps2, 0.8 * bound);
  EXPECT_GT(r.steering_rad, 0.0);  // a left-hand circle
}

TEST(Maneuvers, CoastdownMatchesResistancesOverEquivalentMass) {
  const CarParams& car = test::defaultCar();
  const CoastdownResult r = runCoastdown(car, 20.0);
  const double expected = (0.7 * 400.0 + 180.0) / (190.0 + 4.0 * 0.4 / (0.231 * 0.231));
  EXPECT_NEAR(r.expected_decel_mps2, expected, 1e-9);
  EXPECT_NEAR(r.decel_at_v0_mps2, expected, 0.02 * expected);
}

}  // namespace
}  // namespace codrive::sim
