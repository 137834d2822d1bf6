// The Levenberg-Marquardt solver on fits with known answers.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

#include "identify/levenberg_marquardt.hpp"

namespace codrive::identify {
namespace {

/// y = a exp(-b t) + c sampled without noise: the solver must land on (a, b, c) exactly.
TEST(LevenbergMarquardt, RecoversAnExponentialDecay) {
  const double a = 2.5, b = 1.3, c = 0.4;
  const int n = 60;
  const ResidualFunction f = [&](const Eigen::VectorXd& th, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r.resize(n);
    if (J) J->resize(n, 3);
    for (int i = 0; i < n; ++i) {
      const double t = 0.05 * i;
      const double e = std::exp(-th(1) * t);
      r(i) = th(0) * e + th(2) - (a * std::exp(-b * t) + c);
      if (J) (*J).row(i) << e, -th(0) * t * e, 1.0;
    }
  };
  const Eigen::VectorXd inf = Eigen::VectorXd::Constant(3, INFINITY);
  const LmResult res = solveLevenbergMarquardt(f, Eigen::Vector3d(1.0, 0.2, 0.0), -inf, inf);
  ASSERT_EQ(res.status, LmStatus::kConverged);
  EXPECT_NEAR(res.theta(0), a, 1e-8);
  EXPECT_NEAR(res.theta(1), b, 1e-8);
  EXPECT_NEAR(res.theta(2), c, 1e-8);
  EXPECT_LT(res.cost, 1e-16);
}

/// A straight-line fit through noisy data is linear least squares: LM must agree with the
/// closed form, and its ci95 must be the textbook 1.96 sigma sqrt((A^T A)^-1).
TEST(LevenbergMarquardt, CovarianceOfALinearFitIsTheTextbookOne) {
  const int n = 40;
  Eigen::VectorXd t(n), y(n);
  for (int i = 0; i < n; ++i) {
    t(i) = i * 0.1;
    y(i) = 3.0 - 0.7 * t(i) + 0.05 * std::sin(7.3 * i);  // deterministic "noise"
  }
  const ResidualFunction f = [&](const Eigen::VectorXd& th, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r = (th(0) + th(1) * t.array()).matrix() - y;
    if (J) {
      J->resize(n, 2);
      J->col(0).setOnes();
      J->col(1) = t;
    }
  };
  const Eigen::VectorXd inf = Eigen::VectorXd::Constant(2, INFINITY);
  const LmResult res = solveLevenbergMarquardt(f, Eigen::Vector2d(0.0, 0.0), -inf, inf);
  Eigen::MatrixXd A(n, 2);
  A.col(0).setOnes();
  A.col(1) = t;
  const Eigen::Vector2d x = (A.transpose() * A).ldlt().solve(A.transpose() * y);
  EXPECT_NEAR(res.theta(0), x(0), 1e-9);
  EXPECT_NEAR(res.theta(1), x(1), 1e-9);
  const double sigma2 = (A * x - y).squaredNorm() / (n - 2);
  const Eigen::Matrix2d cov = sigma2 * (A.transpose() * A).inverse();
  EXPECT_NEAR(res.ci95_half(0), 1.96 * std::sqrt(cov(0, 0)), 1e-9);
  EXPECT_NEAR(res.ci95_half(1), 1.96 * std::sqrt(cov(1, 1)), 1e-9);
}

/// The Magic Formula itself, fitted with the finite-difference Jacobian inside a box.
TEST(LevenbergMarquardt, FitsAMagicFormulaCurveWithinBounds) {
  const double B = 12.0, C = 1.4, D = 1.6;
  const int n = 80;
  const ResidualFunction g = [&](const Eigen::VectorXd& th, Eigen::VectorXd& r, Eigen::MatrixXd*) {
    r.resize(n);
    for (int i = 0; i < n; ++i) {
      const double a = -0.3 + 0.6 * i / (n - 1);
      r(i) = th(2) * std::sin(th(1) * std::atan(th(0) * a)) - D * std::sin(C * std::atan(B * a));
    }
  };
  const ResidualFunction f = [&](const Eigen::VectorXd& th, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    g(th, r, nullptr);
    if (J) *J = finiteDifferenceJacobian(g, th);
  };
  const LmResult res = solveLevenbergMarquardt(f, Eigen::Vector3d(8.0, 1.9, 1.0), Eigen::Vector3d(0.5, 0.3, 0.1),
                                               Eigen::Vector3d(100.0, 1.99, 5.0));
  ASSERT_TRUE(res.ok());
  EXPECT_NEAR(res.theta(0), B, 1e-6);
  EXPECT_NEAR(res.theta(1), C, 1e-6);
  EXPECT_NEAR(res.theta(2), D, 1e-6);
}

TEST(LevenbergMarquardt, ReportsTooFewResidualsAndNonFiniteStarts) {
  const ResidualFunction few = [](const Eigen::VectorXd& th, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r = th;
    if (J) *J = Eigen::MatrixXd::Identity(th.size(), th.size());
  };
  const Eigen::VectorXd inf = Eigen::VectorXd::Constant(2, INFINITY);
  EXPECT_EQ(solveLevenbergMarquardt(few, Eigen::Vector2d(1, 1), -inf, inf).status, LmStatus::kTooFewResiduals);
  const ResidualFunction nan = [](const Eigen::VectorXd& th, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r = Eigen::VectorXd::Constant(5, NAN);
    if (J) *J = Eigen::MatrixXd::Zero(5, th.size());
  };
  EXPECT_EQ(solveLevenbergMarquardt(nan, Eigen::Vector2d(1, 1), -inf, inf).status, LmStatus::kNonFinite);
}

}  // namespace
}  // namespace codrive::identify
