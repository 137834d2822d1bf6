// TRO on a circle: the periodic optimum is steady-state cornering, at the speed an independent
// steady-state solution of the bicycle model's equations gives at the same radius.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "model/constraints.hpp"
#include "planning/tro.hpp"
#include "support/bundled_tro.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::planning {
namespace {

namespace X = model::X;

/// The fastest steady-state cornering of the bicycle model on a circle of CoG radius rho: the
/// steady-state equations v_x_dot = v_y_dot = r_dot = 0 (with r = V / rho) together with both
/// friction ellipses active, solved by damped Newton for (beta, delta, F_M, M_tv, V).
struct SteadyState {
  bool ok = false;
  double speed_mps = 0.0;
  model::State x;
  double mtv_nm = 0.0;
};

SteadyState maxSteadyState(const model::VehicleParams& p, double rho) {
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  const double grip = p.ellipse_lambda * std::min(p.tyre_front.d_1, p.tyre_rear.d_1);
  const double v0 = std::sqrt(grip * 9.81 / std::max(1.0 / rho - grip * p.lift_coeff_ns2pm2 / p.mass_kg, 1e-3));
  Vec5 q;
  q << 0.0, std::atan(p.wheelbase_m() / rho), 0.5 * p.drag_coeff_ns2pm2 * v0 * v0, 0.0, v0;
  auto state = [&](const Vec5& y) {
    model::State x = model::State::Zero();
    x(X::kVx) = y(4) * std::cos(y(0));
    x(X::kVy) = y(4) * std::sin(y(0));
    x(X::kR) = y(4) / rho;
    x(X::kDelta) = y(1);
    x(X::kFm) = y(2);
    return x;
  };
  auto residual = [&](const Vec5& y) {
    model::Input u = model::Input::Zero();
    u(model::U::kMtv) = y(3);
    const model::State x = state(y);
    const model::State dx = model::timeDerivative<double>(p, x, u, 0.0);
    const model::ConstraintsT<double> g = model::pathConstraints(p, x, model::PathPoint{0.0, 1e3, 1e3});
    Vec5 f;
    f << dx(X::kVx), dx(X::kVy), dx(X::kR), g(model::G::kEllipseFront), g(model::G::kEllipseRear);
    return f;
  };
  for (int it = 0; it < 500 && residual(q).norm() > 1e-12; ++it) {
    Eigen::Matrix<double, 5, 5> j;
    Vec5 h;
    h << 1e-7, 1e-7, 1e-4, 1e-4, 1e-6;
    for (int c = 0; c < 5; ++c) {
      Vec5 qp = q, qm = q;
      qp(c) += h(c);
      qm(c) -= h(c);
      j.col(c) = (residual(qp) - residual(qm)) / (2.0 * h(c));
    }
    const Vec5 step = j.fullPivLu().solve(residual(q));
    // damped: stay on the physical branch of small slip angles
    q -= step / std::max({1.0, std::abs(step(0)) / 0.02, std::abs(step(1)) / 0.02, std::abs(step(4)) / 1.0});
  }
  SteadyState ss;
  ss.x = state(q);
  ss.mtv_nm = q(3);
  ss.speed_mps = q(4);
  ss.ok = residual(q).norm() < 1e-9 && std::abs(q(0)) < 0.3 && std::abs(q(1)) <= p.delta_max_rad &&
          std::abs(q(3)) <= p.mtv_max_nm;
  return ss;
}

void checkCircle(double radius_m) {
  const model::VehicleParams& p = testing::bundledVehicle();
  const PathSamples path = circleSamples(radius_m, 2.0, 2.0, 0.5);
  TroSettings settings = testing::bundledTro();
  const TroResult r = solveTro(p, path, settings);
  ASSERT_TRUE(r.optimal) << r.status;
  // Periodic optimum on a circle: every stage the same steady state.
  for (const model::State& x : r.x) EXPECT_LT((x - r.x.front()).cwiseAbs().maxCoeff(), 1e-3 * (1.0 + x.norm()));
  const model::State& x = r.x.front();
  const double speed = std::hypot(x(X::kVx), x(X::kVy));
  const double rho = radius_m - x(X::kN);  // CoG path radius (counter-clockwise circle, n left)
  EXPECT_NEAR(x(X::kR), speed / rho, 1e-6 * speed / rho) << "the car follows the circle";
  const SteadyState ss = maxSteadyState(p, rho);
  ASSERT_TRUE(ss.ok);
  const double v_ss = ss.speed_mps;
  EXPECT_LT(model::pathConstraints(p, ss.x, model::PathPoint{})(model::G::kPowerDrive), 0.0);
  EXPECT_NEAR(speed, v_ss, 0.01 * v_ss) << "TRO " << speed << " m/s vs steady state " << v_ss << " m/s";
}

TEST(TroCircle, TightCircleIsSteadyStateCornering) { checkCircle(15.0); }
TEST(TroCircle, WideCircleIsSteadyStateCornering) { checkCircle(40.0); }

TEST(TroCircle, SpeedLimitHolds) {
  const model::VehicleParams& p = testing::bundledVehicle();
  TroSettings settings = testing::bundledTro();
  settings.vmax_mps = 10.0;
  const TroResult r = solveTro(p, circleSamples(30.0, 2.0, 2.0, 0.5), settings);
  ASSERT_TRUE(r.optimal) << r.status;
  for (const model::State& x : r.x) EXPECT_LE(x(X::kVx), 10.0 + 1e-6);
  EXPECT_NEAR(r.x.front()(X::kVx), 10.0, 1e-4);
}

}  // namespace
}  // namespace codrive::planning
