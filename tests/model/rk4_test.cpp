// The shared RK4 step: fourth order on a linear ODE against its exact exponential solution, exact
// for a polynomial right-hand side of degree three in time, and the stage formula's rounding.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "model/rk4.hpp"

namespace codrive::model {
namespace {

/// x' = A x with a damped oscillator A: x(t) = exp(A t) x0 in closed form.
Eigen::Vector2d exactOscillator(double t) {
  // A = [[-a, -w], [w, -a]]: x(t) = e^{-a t} R(w t) x0 with x0 = (1, 0)
  const double a = 0.3, w = 2.0;
  return std::exp(-a * t) * Eigen::Vector2d(std::cos(w * t), std::sin(w * t));
}

double errorAfterOneSecond(int steps) {
  Eigen::Matrix2d A;
  A << -0.3, -2.0, 2.0, -0.3;
  const auto f = [&A](const Eigen::Vector2d& x) -> Eigen::Vector2d { return A * x; };
  Eigen::Vector2d x(1.0, 0.0);
  const double h = 1.0 / steps;
  for (int i = 0; i < steps; ++i) x = rk4(f, x, h);
  return (x - exactOscillator(1.0)).norm();
}

TEST(Rk4, ALinearOdeConvergesAtFourthOrder) {
  const double e20 = errorAfterOneSecond(20), e40 = errorAfterOneSecond(40), e80 = errorAfterOneSecond(80);
  EXPECT_LT(e20, 1e-5);
  // halving the step divides the global error by 2^4
  EXPECT_NEAR(std::log2(e20 / e40), 4.0, 0.1);
  EXPECT_NEAR(std::log2(e40 / e80), 4.0, 0.1);
}

TEST(Rk4, StagesAtTheirPlaceInTheStepIntegrateACubicInTimeExactly) {
  // x' = 1 + 3 t^2 + 4 t^3 from t0 over h, with t = t0 + c h: x(t0 + h) - x(t0) = [t + t^3 + t^4]
  const double t0 = 0.7, h = 0.25;
  const auto f = [&](double c, const double&) {
    const double t = t0 + c * h;
    return 1.0 + 3.0 * t * t + 4.0 * t * t * t;
  };
  const auto prim = [](double t) { return t + t * t * t + t * t * t * t; };
  EXPECT_NEAR(rk4Stages(f, 2.0, h), 2.0 + prim(t0 + h) - prim(t0), 1e-14);
}

TEST(Rk4, TheStepIsTheClassicalStageFormula) {
  // the former copies wrote the step out as below: the shared one must round the same way
  const auto f = [](const Eigen::Vector3d& x) -> Eigen::Vector3d {
    return Eigen::Vector3d(std::sin(x(1)) - 0.1 * x(0), x(0) * x(2), -x(1) * x(1));
  };
  const Eigen::Vector3d x(0.3, -1.2, 2.5);
  const double h = 1e-3;
  const Eigen::Vector3d k1 = f(x);
  const Eigen::Vector3d k2 = f(x + 0.5 * h * k1);
  const Eigen::Vector3d k3 = f(x + 0.5 * h * k2);
  const Eigen::Vector3d k4 = f(x + h * k3);
  const Eigen::Vector3d expected = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  const Eigen::Vector3d got = rk4(f, x, h);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(got(i), expected(i)) << i;
}

}  // namespace
}  // namespace codrive::model
