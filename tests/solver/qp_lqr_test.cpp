// Unconstrained linear-quadratic regulator: the solver must reproduce the closed-form backward
// Riccati (DARE) iteration, its feedback gains, cost-to-go and costates.
#include <gtest/gtest.h>

#include "solver/qp/riccati_qp_solver.hpp"

namespace codrive::solver::test {
namespace {

struct Lqr {
  Eigen::MatrixXd A, B, Q, R, Qf;
};

// Double integrator pair (position, velocity) x 2 axes, sampled at 0.1 s.
Lqr doubleIntegrator() {
  const double dt = 0.1;
  Lqr l;
  l.A = Eigen::MatrixXd::Identity(4, 4);
  l.A(0, 1) = l.A(2, 3) = dt;
  l.B = Eigen::MatrixXd::Zero(4, 2);
  l.B(0, 0) = l.B(2, 1) = 0.5 * dt * dt;
  l.B(1, 0) = l.B(3, 1) = dt;
  l.Q = Eigen::Vector4d(10.0, 1.0, 5.0, 0.5).asDiagonal();
  l.R = Eigen::Vector2d(0.1, 0.3).asDiagonal();
  l.Qf = 5.0 * l.Q;
  return l;
}

OcpQp lqrProblem(const Lqr& l, int N, const Eigen::VectorXd& x0) {
  OcpQp qp(OcpQpDims::uniform(N, 4, 2, 0, true));
  for (int k = 0; k < N; ++k) {
    qp.A[k] = l.A;
    qp.B[k] = l.B;
    qp.Q[k] = l.Q;
    qp.R[k] = l.R;
  }
  qp.Q[N] = l.Qf;
  qp.x0 = x0;
  return qp;
}

TEST(QpLqr, EqualsBackwardRiccatiClosedForm) {
  const Lqr l = doubleIntegrator();
  const int N = 30;
  const Eigen::Vector4d x0(1.0, -0.5, -2.0, 0.3);
  const OcpQp qp = lqrProblem(l, N, x0);

  // Closed form: P_N = Qf, K_k = -(R + B'PB)^{-1} B'PA, P_k = Q + A'PA + A'PB K_k.
  std::vector<Eigen::MatrixXd> P(N + 1), K(N);
  P[N] = l.Qf;
  for (int k = N - 1; k >= 0; --k) {
    const Eigen::MatrixXd& Pn = P[k + 1];
    K[k] = -(l.R + l.B.transpose() * Pn * l.B).ldlt().solve(l.B.transpose() * Pn * l.A);
    P[k] = l.Q + l.A.transpose() * Pn * l.A + l.A.transpose() * Pn * l.B * K[k];
  }

  RiccatiQpSolver solver(qp.dims);
  OcpQpSolution sol(qp.dims);
  ASSERT_EQ(solver.solve(qp, sol), QpStatus::Solved);
  EXPECT_LE(solver.stats().iterations, 2);  // no inequalities: one Newton step is exact

  Eigen::VectorXd x = x0;
  for (int k = 0; k < N; ++k) {
    const Eigen::VectorXd u = K[k] * x;
    EXPECT_LT((sol.u[k] - u).lpNorm<Eigen::Infinity>(), 1e-10) << "stage " << k;
    EXPECT_LT((sol.x[k] - x).lpNorm<Eigen::Infinity>(), 1e-10) << "stage " << k;
    x = l.A * x + l.B * u;
    // Costate of the dynamics: gradient of the cost-to-go at the next state.
    EXPECT_LT((sol.pi[k] - P[k + 1] * x).lpNorm<Eigen::Infinity>(), 1e-9) << "stage " << k;
  }
  EXPECT_LT((sol.x[N] - x).lpNorm<Eigen::Infinity>(), 1e-10);
  const double cost_to_go = 0.5 * x0.dot(P[0] * x0);
  EXPECT_NEAR(objective(qp, sol), cost_to_go, 1e-10 * cost_to_go);
}

TEST(QpLqr, LongHorizonFirstInputIsStationaryDareFeedback) {
  const Lqr l = doubleIntegrator();
  // Stationary DARE solution by fixed-point iteration from Q.
  Eigen::MatrixXd P = l.Q;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::MatrixXd K =
        -(l.R + l.B.transpose() * P * l.B).ldlt().solve(l.B.transpose() * P * l.A);
    const Eigen::MatrixXd next = l.Q + l.A.transpose() * P * l.A + l.A.transpose() * P * l.B * K;
    if ((next - P).lpNorm<Eigen::Infinity>() < 1e-13 * P.lpNorm<Eigen::Infinity>()) break;
    P = next;
  }
  const Eigen::MatrixXd K_inf =
      -(l.R + l.B.transpose() * P * l.B).ldlt().solve(l.B.transpose() * P * l.A);
  const Eigen::Vector4d x0(0.4, 0.0, -1.0, 1.0);
  const OcpQp qp = lqrProblem(l, 300, x0);
  RiccatiQpSolver solver(qp.dims);
  OcpQpSolution sol(qp.dims);
  ASSERT_EQ(solver.solve(qp, sol), QpStatus::Solved);
  EXPECT_LT((sol.u[0] - K_inf * x0).lpNorm<Eigen::Infinity>(), 1e-8);
  EXPECT_NEAR(objective(qp, sol), 0.5 * x0.dot(P * x0), 1e-8 * x0.dot(P * x0));
}

}  // namespace
}  // namespace codrive::solver::test
