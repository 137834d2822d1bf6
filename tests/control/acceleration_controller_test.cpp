// Acceleration PID with feed-forward: feed-forward on a point-mass car with drag, anti-windup.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/acceleration_controller.hpp"
#include "control/steering_compensator.hpp"
#include "support/bundled_llc.hpp"

namespace codrive::control {
namespace {

/// Point-mass car matching the nominal data: chassis plus wheel inertia, drag and rolling.
double pointMassAccel(const LlcVehicle& car, double total_torque_nm, double v) {
  const double force = total_torque_nm / car.wheel_radius_m - car.drag_coeff_ns2pm2 * v * v -
                       car.rolling_resistance_n;
  return force / car.equivalentMass_kg();
}

TEST(AccelerationController, FeedForwardAloneTracksConstantAcceleration) {
  const LlcVehicle car = testing::bundledLlcVehicle();
  AccelerationControllerParams no_feedback = testing::bundledLlcConfig().full.acceleration;
  no_feedback.kp_nm_per_mps2 = 0.0;
  no_feedback.ki_nm_per_mps = 0.0;
  no_feedback.kd_nms_per_mps2 = 0.0;
  AccelerationController controller(no_feedback, car);
  const double target = 3.0;
  double v = 5.0, a = 0.0;
  const double dt = 0.005;
  for (int k = 0; k < 400; ++k) {  // 2 s
    const auto out = controller.step(target, a, v, dt, -1500.0, 1500.0);
    EXPECT_DOUBLE_EQ(out.feedback_nm, 0.0);
    a = pointMassAccel(car, out.total_torque_nm, v);
    EXPECT_NEAR(a, target, 1e-9);
    v += a * dt;
  }
  EXPECT_NEAR(v, 5.0 + 3.0 * 2.0, 1e-9);
  // The number itself: R (m_eq a + C_d v^2 + C_r).
  EXPECT_NEAR(controller.feedforward_nm(3.0, 10.0),
              car.wheel_radius_m * ((car.mass_kg + 4.0 * car.wheel_inertia_kgm2 / (car.wheel_radius_m * car.wheel_radius_m)) * 3.0 +
                                    car.drag_coeff_ns2pm2 * 100.0 + car.rolling_resistance_n),
              1e-9);
  EXPECT_DOUBLE_EQ(controller.feedforward_nm(0.0, 0.0), 0.0);  // standstill: no creeping torque
}

TEST(AccelerationController, FeedbackRemovesMassMismatch) {
  const LlcVehicle nominal = testing::bundledLlcVehicle();
  LlcVehicle heavier = nominal;
  heavier.mass_kg = 230.0;  // +40 kg (a driver) the controller does not know about
  AccelerationController controller(testing::bundledLlcConfig().full.acceleration, nominal);
  double v = 5.0, a = 0.0;
  for (int k = 0; k < 400; ++k) {
    const auto out = controller.step(2.0, a, v, 0.005, -1500.0, 1500.0);
    a = pointMassAccel(heavier, out.total_torque_nm, v);
    v += a * 0.005;
  }
  EXPECT_NEAR(a, 2.0, 0.02);
}

TEST(AccelerationController, AntiWindupBoundsTheIntegratorUnderSaturation) {
  const LlcVehicle car = testing::bundledLlcVehicle();
  AccelerationController controller(testing::bundledLlcConfig().full.acceleration, car);
  const double limit = 600.0;  // the wheels cannot deliver the 20 m/s^2 asked for
  double v = 5.0, a = 0.0;
  AccelerationControllerOutput out;
  for (int k = 0; k < 2000; ++k) {  // 10 s of saturation
    out = controller.step(20.0, a, v, 0.005, -limit, limit);
    EXPECT_LE(out.total_torque_nm, limit);
    a = pointMassAccel(car, out.total_torque_nm, 5.0);  // speed held: stationary saturation
  }
  EXPECT_TRUE(out.saturated);
  // Conditional integration stops once the unclamped demand reaches the limit: the integral
  // never exceeds what brings the demand to the limit (plus one step's growth).
  const double error = 20.0 - a;
  const double ff = controller.feedforward_nm(20.0, v);
  const double p = testing::bundledLlcConfig().full.acceleration.kp_nm_per_mps2 * error;
  EXPECT_LE(out.integral_nm, std::max(limit - ff - p, 0.0) + 200.0 * error * 0.005 + 1e-9);
  // Without windup the output leaves saturation on the first tick of a reachable target.
  const auto recovered = controller.step(1.0, a, v, 0.005, -limit, limit);
  EXPECT_LT(recovered.total_torque_nm, limit);
  EXPECT_FALSE(recovered.saturated);
}

TEST(AccelerationController, IgnoresANonFiniteMeasurement) {
  const LlcVehicle car = testing::bundledLlcVehicle();
  AccelerationController controller(testing::bundledLlcConfig().full.acceleration, car);
  const auto out = controller.step(2.0, NAN, 10.0, 0.005, -1500.0, 1500.0);
  EXPECT_TRUE(std::isfinite(out.total_torque_nm));
  EXPECT_DOUBLE_EQ(out.feedback_nm, 0.0);
  EXPECT_DOUBLE_EQ(out.total_torque_nm, controller.feedforward_nm(2.0, 10.0));
}

TEST(SteeringCompensator, FormulaAndClamping) {
  const SteeringCompensatorParams p{0.5, 0.02};
  // delta_t + K_P (delta_t - delta) + K_D (ddelta_t - ddelta)
  EXPECT_NEAR(compensatedSteering_rad(p, 0.2, 0.5, 0.15, 0.1, 0.5),
              0.2 + 0.5 * 0.05 + 0.02 * 0.4, 1e-15);
  EXPECT_NEAR(compensatedSteering_rad(p, -0.1, 0.0, -0.1, 0.0, 0.5), -0.1, 1e-15);
  EXPECT_DOUBLE_EQ(compensatedSteering_rad(p, 0.45, 1.0, 0.2, 0.0, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(compensatedSteering_rad(p, -0.45, -1.0, -0.2, 0.0, 0.5), -0.5);
  // A broken sensor drops the feedback instead of producing NaN.
  EXPECT_DOUBLE_EQ(compensatedSteering_rad(p, 0.2, 0.5, NAN, NAN, 0.5), 0.2);
  EXPECT_DOUBLE_EQ(compensatedSteering_rad(p, NAN, 0.5, 0.1, 0.0, 0.5), 0.0);
}

}  // namespace
}  // namespace codrive::control
