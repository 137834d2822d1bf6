// Infeasible hard constraints must be reported as such; the same constraints made soft must give
// the least-violating solution.
#include <gtest/gtest.h>

#include <limits>

#include "qp_test_util.hpp"
#include "solver/qp/riccati_qp_solver.hpp"

namespace codrive::solver::test {
namespace {

// Scalar integrator x_{k+1} = x_k + u_k, |u| <= 1, tiny input cost.
OcpQp integrator(int N, double x0) {
  OcpQp qp(OcpQpDims::uniform(N, 1, 1, 0, true));
  for (int k = 0; k < N; ++k) {
    qp.A[k].setConstant(1.0);
    qp.B[k].setConstant(1.0);
    qp.R[k].setConstant(1e-3);
    qp.lbu[k].setConstant(-1.0);
    qp.ubu[k].setConstant(1.0);
  }
  qp.x0.setConstant(x0);
  return qp;
}

// `by_iterating`: found by the interior-point iterations (a Farkas ray of the multipliers),
// not by the check of single rows before them.
void expectInfeasible(const OcpQp& qp, bool by_iterating = true) {
  RiccatiQpSolver solver(qp.dims);
  OcpQpSolution sol(qp.dims);
  EXPECT_EQ(solver.solve(qp, sol), QpStatus::Infeasible) << solver.stats().message;
  EXPECT_LT(solver.stats().iterations, solver.settings().max_iterations);
  if (by_iterating) {
    EXPECT_GT(solver.stats().iterations, 0);
  }
  EXPECT_TRUE(allFinite(sol.x) && allFinite(sol.u) && allFinite(sol.pi));
}

TEST(QpInfeasible, UnreachableTerminalState) {
  OcpQp qp = integrator(5, 0.0);
  qp.lbx[5].setConstant(10.0);  // five unit steps cannot reach 10
  expectInfeasible(qp);
}

TEST(QpInfeasible, StateBoundViolatedByTheDynamics) {
  OcpQp qp = integrator(6, 5.0);
  for (int k = 1; k <= 6; ++k) {
    qp.lbx[k].setConstant(-1.0);
    qp.ubx[k].setConstant(1.0);
  }
  expectInfeasible(qp);
}

TEST(QpInfeasible, BoxAndGeneralRowContradict) {
  OcpQp qp(OcpQpDims::uniform(1, 1, 1, 1, true));
  qp.A[0].setConstant(1.0);
  qp.B[0].setConstant(1.0);
  qp.R[0].setConstant(1.0);
  qp.lbx[1].setConstant(2.0);  // x_1 >= 2
  qp.C[1].setConstant(1.0);
  qp.ug[1].setConstant(1.0);   // x_1 <= 1
  expectInfeasible(qp);
}

TEST(QpInfeasible, RandomHorizonWithUnreachableTarget) {
  // A 40-stage, 3-state chain whose inputs are too weak for a terminal box.
  OcpQp qp(OcpQpDims::uniform(40, 3, 1, 0, true));
  for (int k = 0; k < 40; ++k) {
    qp.A[k] << 1.0, 0.1, 0.0, 0.0, 1.0, 0.1, 0.0, 0.0, 0.98;
    qp.B[k] << 0.0, 0.0, 0.1;
    qp.Q[k].setIdentity();
    qp.R[k].setConstant(0.1);
    qp.lbu[k].setConstant(-1.0);
    qp.ubu[k].setConstant(1.0);
  }
  qp.lbx[40].setConstant(50.0);
  expectInfeasible(qp);
}

TEST(QpInfeasible, ContradictoryBoundsOfOneRow) {
  OcpQp qp = integrator(3, 0.0);
  qp.lbu[1].setConstant(0.5);
  qp.ubu[1].setConstant(-0.5);
  expectInfeasible(qp, false);
}

// x_1 >= 2 (box, soft) and x_1 <= 1 (general row, soft), x_1 = u_0 free of cost otherwise:
// the optimum balances the two marginal penalties, z_l + Zl s_l = z_u + Zu s_u, s_l + s_u = 1.
OcpQp conflictingSoftRows(double z_l, double Z_l, double z_u, double Z_u) {
  OcpQp qp(OcpQpDims::uniform(1, 1, 1, 1, true));
  qp.A[0].setConstant(1.0);
  qp.B[0].setConstant(1.0);
  qp.lbx[1].setConstant(2.0);
  qp.soft_x[1].lin_lower.setConstant(z_l);
  qp.soft_x[1].quad_lower.setConstant(Z_l);
  qp.C[1].setConstant(1.0);
  qp.ug[1].setConstant(1.0);
  qp.soft_g[1].lin_upper.setConstant(z_u);
  qp.soft_g[1].quad_upper.setConstant(Z_u);
  return qp;
}

TEST(QpSoft, EqualPenaltiesMeetInTheMiddle) {
  const OcpQp qp = conflictingSoftRows(1.0, 10.0, 1.0, 10.0);
  RiccatiQpSolver solver(qp.dims);
  OcpQpSolution sol(qp.dims);
  ASSERT_EQ(solver.solve(qp, sol), QpStatus::Solved);
  EXPECT_NEAR(sol.x[1][0], 1.5, 1e-8);
  EXPECT_NEAR(sol.slack_lower[1][0], 0.5, 1e-8);  // row 0: box on x (no input on the last stage)
  EXPECT_NEAR(sol.slack_upper[1][1], 0.5, 1e-8);  // row 1: the general row
  EXPECT_NEAR(objective(qp, sol), 2.0 * (1.0 * 0.5 + 0.5 * 10.0 * 0.25), 1e-8);
}

TEST(QpSoft, UnequalLinearAndQuadraticPenalties) {
  // 2 + 4 s_l = 1 + 12 s_u, s_l + s_u = 1  ->  s_l = 11/16, x = 2 - 11/16.
  const OcpQp qp = conflictingSoftRows(2.0, 4.0, 1.0, 12.0);
  RiccatiQpSolver solver(qp.dims);
  OcpQpSolution sol(qp.dims);
  ASSERT_EQ(solver.solve(qp, sol), QpStatus::Solved);
  EXPECT_NEAR(sol.x[1][0], 2.0 - 11.0 / 16.0, 1e-8);
  EXPECT_NEAR(sol.slack_lower[1][0], 11.0 / 16.0, 1e-8);
  EXPECT_NEAR(sol.slack_upper[1][1], 5.0 / 16.0, 1e-8);
  EXPECT_NEAR(sol.lam_lower[1][0], 2.0 + 4.0 * 11.0 / 16.0, 1e-7);  // = marginal penalty
  EXPECT_NEAR(sol.lam_upper[1][1], 1.0 + 12.0 * 5.0 / 16.0, 1e-7);
}

TEST(QpSoft, InfeasibleStateBoundsBecomeLeastViolation) {
  // From x_0 = 5 with |u| <= 1 the state can only come down one unit a step: the soft bound
  // |x| <= 1 is violated by 3, 2, 1 at stages 1..3 and met afterwards.
  OcpQp qp = integrator(6, 5.0);
  for (int k = 1; k <= 6; ++k) {
    qp.lbx[k].setConstant(-1.0);
    qp.ubx[k].setConstant(1.0);
    qp.soft_x[k].lin_lower.setConstant(1.0);
    qp.soft_x[k].lin_upper.setConstant(1.0);
    qp.soft_x[k].quad_lower.setConstant(10.0);
    qp.soft_x[k].quad_upper.setConstant(10.0);
  }
  RiccatiQpSolver solver(qp.dims);
  OcpQpSolution sol(qp.dims);
  ASSERT_EQ(solver.solve(qp, sol), QpStatus::Solved) << solver.stats().message;
  const double expected[] = {0.0, 3.0, 2.0, 1.0, 0.0, 0.0, 0.0};
  for (int k = 1; k <= 6; ++k) {
    const int x_row = qp.dims.nu[k];  // the box on x follows the box on u (none at the last stage)
    EXPECT_NEAR(sol.slack_upper[k][x_row], expected[k], 1e-7) << "stage " << k;
    EXPECT_NEAR(sol.slack_lower[k][x_row], 0.0, 1e-7) << "stage " << k;
  }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sol.u[k][0], -1.0, 1e-7);
}

TEST(QpSoft, HeavilyPenalisedBoundsFarFromTheStartAreNoInfeasibility) {
  // From x_0 = 10 or 20 the soft bound |x| <= 1 is violated by x_0 - 1 - k at stage k until
  // the state reaches it at full input (u = -1): the multipliers grow to the penalty's gradient,
  // 1e4 and more, on a QP whose hard constraints (|u| <= 1) always hold. The default settings
  // once called these infeasible: large multipliers and slow primal progress, with no ray.
  for (const double x0 : {10.0, 20.0})
    for (const double penalty : {1e2, 1e4}) {
      const int N = 40;
      OcpQp qp = integrator(N, x0);
      for (int k = 1; k <= N; ++k) {
        qp.lbx[k].setConstant(-1.0);
        qp.ubx[k].setConstant(1.0);
        qp.soft_x[k].lin_lower.setConstant(penalty);
        qp.soft_x[k].lin_upper.setConstant(penalty);
        qp.soft_x[k].quad_lower.setConstant(10.0 * penalty);
        qp.soft_x[k].quad_upper.setConstant(10.0 * penalty);
      }
      RiccatiQpSolver solver(qp.dims);
      OcpQpSolution sol(qp.dims);
      ASSERT_EQ(solver.solve(qp, sol), QpStatus::Solved)
          << "x0 " << x0 << ", penalty " << penalty << ": " << solver.stats().message;
      const int reach = static_cast<int>(x0) - 1;  // the stage at which x = 1
      for (int k = 1; k <= N; ++k) {
        const int x_row = qp.dims.nu[k];
        EXPECT_NEAR(sol.slack_upper[k][x_row], std::max(0, reach - k), 1e-6) << "x0 " << x0 << ", stage " << k;
      }
      for (int k = 0; k < reach; ++k) EXPECT_NEAR(sol.u[k][0], -1.0, 1e-6) << "x0 " << x0 << ", stage " << k;
    }
}

}  // namespace
}  // namespace codrive::solver::test
