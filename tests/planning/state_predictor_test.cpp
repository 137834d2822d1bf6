// The baseline's latency predictor against analytic motions of the planning model: a straight
// line at constant acceleration, and steady-state cornering on a circular centre line.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "planning/state_predictor.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::planning {
namespace {

namespace X = model::X;
namespace U = model::U;

TEST(StatePredictor, StraightLineAtConstantAccelerationFromThePlansForce) {
  model::VehicleParams p = testing::bundledVehicle();
  p.drag_coeff_ns2pm2 = 0.0;
  p.rolling_resistance_n = 0.0;
  const double a = 4.0;  // m/s^2: 2 F_M = m a on a straight without resistance
  MpcPlan prev;
  prev.t0_s = 0.0;
  prev.dt_s = 0.0375;
  prev.u.assign(40, model::Input::Zero());
  prev.x.assign(41, model::State::Zero());
  PredictedState from;
  from.t_s = 0.01;
  from.s_m = 5.0;
  from.x(X::kVx) = 10.0;
  from.x(X::kFm) = 0.5 * p.mass_kg * a;
  const PredictedState to = predictState(p, {}, [](double) { return 0.0; }, prev, from, 0.5);
  const double t = 0.49;
  EXPECT_NEAR(to.t_s, 0.5, 1e-12);
  EXPECT_NEAR(to.x(X::kVx), 10.0 + a * t, 1e-9);
  EXPECT_NEAR(to.s_m, 5.0 + 10.0 * t + 0.5 * a * t * t, 1e-9);
  EXPECT_NEAR(to.x(X::kN), 0.0, 1e-12);
  EXPECT_NEAR(to.x(X::kVy), 0.0, 1e-12);
}

TEST(StatePredictor, TheInputRatesOfThePreviousPlanMoveTheLiftedStates) {
  const model::VehicleParams& p = testing::bundledVehicle();
  MpcPlan prev;
  prev.t0_s = 0.0;
  prev.dt_s = 0.0375;
  prev.u.assign(40, model::Input::Zero());
  prev.x.assign(41, model::State::Zero());
  for (auto& u : prev.u) u(U::kDDelta) = 0.2;  // rad/s
  PredictedState from;
  from.x(X::kVx) = 10.0;
  const PredictedState to = predictState(p, {}, [](double) { return 0.0; }, prev, from, 0.015);
  EXPECT_NEAR(to.x(X::kDelta), 0.2 * 0.015, 1e-12);
  // past the plan's end the inputs are zero: the lifted states are held
  const PredictedState held = predictState(p, {}, [](double) { return 0.0; }, MpcPlan{}, from, 0.015);
  EXPECT_DOUBLE_EQ(held.x(X::kDelta), 0.0);
  EXPECT_EQ(predictState(p, {}, [](double) { return 0.0; }, prev, from, -1.0).x, from.x);
}

/// Steady-state cornering of the model on a circle of radius rho at speed V: v_x, v_y, r
/// stationary with M_tv = 0, and the heading to the centre line mu = -beta so the car runs
/// parallel to it (n_dot = 0). Solved by Newton for (v_y, delta, F_M).
model::State steadyCircle(const model::VehicleParams& p, double rho, double v) {
  auto state = [&](const Eigen::Vector3d& q) {
    model::State x = model::State::Zero();
    x(X::kVy) = q(0);
    x(X::kVx) = std::sqrt(v * v - q(0) * q(0));
    x(X::kR) = v / rho;
    x(X::kDelta) = q(1);
    x(X::kFm) = q(2);
    x(X::kMu) = -std::atan2(x(X::kVy), x(X::kVx));
    return x;
  };
  auto residual = [&](const Eigen::Vector3d& q) {
    const model::State dx = model::timeDerivative<double>(p, state(q), model::Input::Zero(), 1.0 / rho);
    return Eigen::Vector3d(dx(X::kVx), dx(X::kVy), dx(X::kR));
  };
  Eigen::Vector3d q(0.0, std::atan(p.wheelbase_m() / rho), 100.0);
  for (int it = 0; it < 100 && residual(q).norm() > 1e-12; ++it) {
    Eigen::Matrix3d j;
    const Eigen::Vector3d h(1e-7, 1e-7, 1e-4);
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d qp = q, qm = q;
      qp(c) += h(c);
      qm(c) -= h(c);
      j.col(c) = (residual(qp) - residual(qm)) / (2.0 * h(c));
    }
    q -= j.lu().solve(residual(q));
  }
  EXPECT_LT(residual(q).norm(), 1e-9);
  return state(q);
}

TEST(StatePredictor, SteadyCircleStaysSteadyAndProgressesAtItsSpeed) {
  const model::VehicleParams& p = testing::bundledVehicle();
  const double rho = 20.0, v = 9.0;  // a_y about 4 m/s^2: well inside the grip
  const model::State x0 = steadyCircle(p, rho, v);
  MpcPlan prev;  // no plan: F_M and delta held
  PredictedState from;
  from.x = x0;
  const PredictedState to = predictState(p, {}, [rho](double) { return 1.0 / rho; }, prev, from, 0.5);
  EXPECT_LT((to.x - x0).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(to.s_m, v * 0.5, 1e-6);
}

TEST(StatePredictor, LiftedStatesOfThePlanAreLinearWithinAStage) {
  MpcPlan prev;
  prev.t0_s = 1.0;
  prev.dt_s = 0.04;
  prev.u.assign(2, model::Input::Zero());
  prev.x.assign(3, model::State::Zero());
  prev.x[1](X::kFm) = 100.0;
  prev.x[2](X::kFm) = 300.0;
  EXPECT_NEAR(planLiftedStateAt(prev, 1.02, X::kFm, -1.0), 50.0, 1e-9);
  EXPECT_NEAR(planLiftedStateAt(prev, 1.06, X::kFm, -1.0), 200.0, 1e-9);
  EXPECT_DOUBLE_EQ(planLiftedStateAt(prev, 0.9, X::kFm, -1.0), -1.0);
  EXPECT_DOUBLE_EQ(planLiftedStateAt(prev, 1.09, X::kDelta, -1.0), -1.0);
}

}  // namespace
}  // namespace codrive::planning
