// Physics of the planning model: signs, straight-line acceleration, standstill, tyre forces.
#include <gtest/gtest.h>

#include "model/bicycle_model.hpp"
#include "model/constraints.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::model {
namespace {

State straight(double vx) {
  State x = State::Zero();
  x(X::kVx) = vx;
  return x;
}

TEST(BicycleModel, SteeringLeftTurnsLeft) {
  const VehicleParams& p = testing::bundledVehicle();
  State x = straight(10.0);
  x(X::kDelta) = 0.1;  // left
  const TyreForcesT<double> f = tyreForces(p, x);
  EXPECT_LT(f.alpha_front_rad, 0.0);
  EXPECT_GT(f.fy_front_n, 0.0) << "the front tyre must push the car to the left";
  const State dx = timeDerivative<double>(p, x, Input::Zero(), 0.0);
  EXPECT_GT(dx(X::kR), 0.0) << "yaw acceleration must be counter-clockwise (left)";
  EXPECT_GT(dx(X::kVy), 0.0);
}

TEST(BicycleModel, LateralForceOpposesSlip) {
  const VehicleParams& p = testing::bundledVehicle();
  State x = straight(10.0);
  x(X::kVy) = 0.5;  // sliding to the left
  const TyreForcesT<double> f = tyreForces(p, x);
  EXPECT_GT(f.alpha_rear_rad, 0.0);
  EXPECT_LT(f.fy_rear_n, 0.0);
  EXPECT_LT(f.fy_front_n, 0.0);
}

TEST(BicycleModel, StraightLineAcceleration) {
  const VehicleParams& p = testing::bundledVehicle();
  for (double v : {5.0, 12.0, 20.0}) {
    State x = straight(v);
    x(X::kFm) = 1000.0;
    const State dx = timeDerivative<double>(p, x, Input::Zero(), 0.0);
    const double expected = (2.0 * 1000.0 - p.rolling_resistance_n - p.drag_coeff_ns2pm2 * v * v) / p.mass_kg;
    EXPECT_NEAR(dx(X::kVx), expected, 1e-12);
    EXPECT_NEAR(dx(X::kVy), 0.0, 1e-12);
    EXPECT_NEAR(dx(X::kR), 0.0, 1e-12);
    EXPECT_NEAR(progressRate(x, 0.0), v, 1e-12);
  }
}

TEST(BicycleModel, TorqueVectoringMomentActsOnYaw) {
  const VehicleParams& p = testing::bundledVehicle();
  Input u = Input::Zero();
  u(U::kMtv) = 220.0;
  const State dx = timeDerivative<double>(p, straight(10.0), u, 0.0);
  EXPECT_NEAR(dx(X::kR), 220.0 / p.yaw_inertia_kgm2, 1e-12);
}

TEST(BicycleModel, AxleLoadsIncludeDownforce) {
  const VehicleParams& p = testing::bundledVehicle();
  const double v = 20.0;
  const TyreForcesT<double> f = tyreForces(p, straight(v));
  EXPECT_NEAR(f.fn_front_n + f.fn_rear_n, p.mass_kg * 9.81 + p.lift_coeff_ns2pm2 * v * v, 1e-9);
  EXPECT_NEAR(f.fn_front_n / f.fn_rear_n, p.lr_m / p.lf_m, 1e-12);
}

TEST(BicycleModel, CurvilinearKinematics) {
  const VehicleParams& p = testing::bundledVehicle();
  State x = straight(10.0);
  x(X::kN) = 0.5;
  x(X::kMu) = 0.1;
  const double kappa = 0.05;
  const double sdot = progressRate(x, kappa);
  EXPECT_NEAR(sdot, 10.0 * std::cos(0.1) / (1.0 - 0.5 * kappa), 1e-12);
  const State dx = timeDerivative<double>(p, x, Input::Zero(), kappa);
  EXPECT_NEAR(dx(X::kN), 10.0 * std::sin(0.1), 1e-12);
  EXPECT_NEAR(dx(X::kMu), -kappa * sdot, 1e-12);
}

TEST(BicycleModel, StandstillIsFiniteAndAtRest) {
  const VehicleParams& p = testing::bundledVehicle();
  const State dx = timeDerivative<double>(p, State::Zero(), Input::Zero(), 0.1);
  EXPECT_TRUE(dx.allFinite());
  EXPECT_NEAR(dx.norm(), 0.0, 1e-12) << "no force, no motion at standstill";
  // Pulling away with the wheels steered follows the kinematic bicycle.
  State x = straight(0.5);
  x(X::kDelta) = 0.2;
  State kin = x;
  kin(X::kVy) = 0.5 * std::tan(0.2) * p.lr_m / p.wheelbase_m();
  kin(X::kR) = 0.5 * std::tan(0.2) / p.wheelbase_m();
  const State dk = timeDerivative<double>(p, kin, Input::Zero(), 0.0);
  EXPECT_TRUE(dk.allFinite());
  EXPECT_NEAR(dk(X::kR), dk(X::kVx) * std::tan(0.2) / p.wheelbase_m(), 1e-9);
}

TEST(BicycleModel, LowSpeedStateIsKinematicBelowAndMeasuredAbove) {
  const VehicleParams& p = testing::bundledVehicle();
  const LowSpeedBlend blend{1.5, 3.0};
  State x = straight(1.0);
  x(X::kDelta) = 0.2;
  x(X::kVy) = 0.3;  // sensor noise over a small v_x
  x(X::kR) = -0.4;
  const State slow = lowSpeedConsistentState(p, x, blend);
  EXPECT_NEAR(slow(X::kVy), 1.0 * std::tan(0.2) * p.lr_m / p.wheelbase_m(), 1e-12);
  EXPECT_NEAR(slow(X::kR), 1.0 * std::tan(0.2) / p.wheelbase_m(), 1e-12);
  EXPECT_EQ(slow(X::kVx), x(X::kVx));
  EXPECT_EQ(slow(X::kDelta), x(X::kDelta));
  x(X::kVx) = 3.0;
  EXPECT_EQ(lowSpeedConsistentState(p, x, blend), x) << "at speed the measurement is kept";
  x(X::kVx) = 2.25;  // half way: the model's own blend weight, 1/2
  const State mid = lowSpeedConsistentState(p, x, blend);
  EXPECT_NEAR(mid(X::kR), 0.5 * (-0.4) + 0.5 * 2.25 * std::tan(0.2) / p.wheelbase_m(), 1e-12);
}

TEST(Constraints, TrackConstraintUsesBodyCorners) {
  const VehicleParams& p = testing::bundledVehicle();
  State x = straight(10.0);
  const PathPoint pp{0.0, 2.0, 2.0};
  ConstraintsT<double> g = pathConstraints(p, x, pp);
  EXPECT_NEAR(g(G::kLeftPlus), p.corner_width_m - 2.0, 1e-12);
  x(X::kMu) = 0.2;
  x(X::kN) = 0.3;
  g = pathConstraints(p, x, pp);
  const double worst = 0.3 + p.corner_length_m * std::sin(0.2) + p.corner_width_m * std::cos(0.2) - 2.0;
  EXPECT_NEAR(std::max(g(G::kLeftPlus), g(G::kLeftMinus)), worst, 1e-12);
  x(X::kMu) = -0.2;
  g = pathConstraints(p, x, pp);
  EXPECT_NEAR(std::max(g(G::kLeftPlus), g(G::kLeftMinus)), worst, 1e-12) << "sin|mu| is symmetric";
}

TEST(Constraints, FrictionEllipse) {
  const VehicleParams& p = testing::bundledVehicle();
  State x = straight(10.0);
  const TyreForcesT<double> f = tyreForces(p, x);
  x(X::kFm) = p.ellipse_lambda * p.tyre_front.d_1 * f.fn_front_n / p.ellipse_rho_long;
  const ConstraintsT<double> g = pathConstraints(p, x, PathPoint{});
  EXPECT_NEAR(g(G::kEllipseFront), 0.0, 1e-12);
  EXPECT_LT(g(G::kEllipseRear), 1e-12);
}

}  // namespace
}  // namespace codrive::model

namespace codrive::model {
namespace {

TEST(TyreForces, EachAxleUsesItsOwnMagicFormula) {
  VehicleParams p = testing::bundledVehicle();
  p.tyre_rear = {16.0, 1.5, 1.2};
  State x = State::Zero();
  x(X::kVx) = 15.0;
  x(X::kVy) = 0.6;  // pure side-slip: both axles see the same slip angle
  const TyreForcesT<double> f = tyreForces(p, x);
  ASSERT_NEAR(f.alpha_front_rad, f.alpha_rear_rad, 1e-12);
  const double a = f.alpha_front_rad;
  EXPECT_NEAR(f.fy_front_n, -f.fn_front_n * p.tyre_front.d_1 * std::sin(p.tyre_front.c_1 * std::atan(p.tyre_front.b_1 * a)), 1e-9);
  EXPECT_NEAR(f.fy_rear_n, -f.fn_rear_n * 1.2 * std::sin(1.5 * std::atan(16.0 * a)), 1e-9);
  // each axle's slip row reaches zero at its own peak
  x(X::kVy) = slipSpeed(15.0) * std::tan(peakSlipAngle(p.tyre_rear));
  const ConstraintsT<double> g = pathConstraints(p, x, PathPoint{});
  EXPECT_NEAR(g(G::kSlipRearPos), 0.0, 1e-9);
  EXPECT_LT(g(G::kSlipFrontPos), 0.0) << "the front's peak slip angle is larger";
}

}  // namespace
}  // namespace codrive::model
