#include <gtest/gtest.h>

#include <cmath>

#include "control/motor_controller.hpp"
#include "control/wheel_geometry.hpp"
#include "sim/car/maneuvers.hpp"
#include "support/sim_test_util.hpp"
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
  const control::WheelGeometry geometry{car.chassis.lf_m, car.chassis.lr_m, car.chassis.track_front_m};
  // on the estimate, as on the car: measured wheel speeds against the estimated ground speeds
  const LaunchResult r = runLaunch(car, [&](const WheelArray& request, const VehicleState& est, double dt) {
    return tc.step(request, est.omega_radps,
                   control::wheelGroundSpeeds(est.vx_mps, est.vy_mps, est.r_radps, est.delta_rad, geometry), dt);
  });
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

TEST(Maneuvers, OnTheBundledSensorsTheDriversAreCloseToIdeal) {
  // the vehicle file's sensors (noise, 10 ms latency): the traction control reacts to the spin
  // late and cuts torque on noise, the circle driver wanders on the noisy pose
  const CarParams& car = test::defaultCar();
  const CarParams ideal = withIdealSensors(car);
  control::MotorControllerParams mp = codrive::testing::bundledLlcConfig().motor;
  mp.traction_control = true;
  mp.torque_max_nm = car.powertrain.motor_torque_max_nm;
  mp.wheel_radius_m = car.wheels.radius_m;
  const control::WheelGeometry geometry{car.chassis.lf_m, car.chassis.lr_m, car.chassis.track_front_m};
  auto launch = [&](const CarParams& c) {
    control::MotorController tc(mp);
    return runLaunch(c, [&](const WheelArray& request, const VehicleState& est, double dt) {
      return tc.step(request, est.omega_radps,
                     control::wheelGroundSpeeds(est.vx_mps, est.vy_mps, est.r_radps, est.delta_rad, geometry), dt);
    });
  };
  const LaunchResult sensed = launch(car);
  ASSERT_TRUE(sensed.reached_100_kmh);
  EXPECT_NEAR(sensed.time_0_100_kmh_s, kPaper0To100_s, 0.15 * kPaper0To100_s);
  EXPECT_GT(sensed.time_0_100_kmh_s, launch(ideal).time_0_100_kmh_s) << "the estimate costs time";
  EXPECT_LT(sensed.max_slip_ratio_moving_1, mp.slip_ratio_max_1 + 0.05);
  const SkidpadResult circle = runSkidpad(car);
  EXPECT_NEAR(circle.radius_m, circle.target_radius_m, 0.3);
  EXPECT_NEAR(circle.steady_ay_mps2, runSkidpad(ideal).steady_ay_mps2, 0.01 * circle.steady_ay_mps2);
}

TEST(Maneuvers, DriveOnTheEstimateAndReportTheTruth) {
  // the driver sees the estimate of the vehicle file's sensors, one step after its stamp
  CarParams car = test::defaultCar();
  ASSERT_TRUE(car.sensors.noise_enabled);
  const double visible_s = car.delays.sensors_s - car.delays.sensors_unstamped_s;
  int rows = 0, noisy = 0;
  const CoastdownResult noisy_run = runCoastdown(car, 20.0, [&](const Car& c, const VehicleState& est,
                                                                const ActuatorCommand& sent) {
    EXPECT_DOUBLE_EQ(sent.torque_nm[kFL], 0.0);
    if (c.time() < 0.05) return;
    EXPECT_NEAR(c.time() - est.t_s, visible_s + 1e-3, 1e-9);
    EXPECT_NEAR(est.vx_mps, c.state().vx_mps, 0.5);
    noisy += est.vx_mps != c.state().vx_mps;
    ++rows;
  });
  EXPECT_GT(rows, 100);
  EXPECT_GT(noisy, rows / 2);
  // the figures are the plant's, from its true state: the same without noise
  car.sensors.noise_enabled = false;
  const CoastdownResult clean = runCoastdown(car, 20.0);
  EXPECT_EQ(noisy_run.decel_at_v0_mps2, clean.decel_at_v0_mps2);
}

}  // namespace
}  // namespace codrive::sim
