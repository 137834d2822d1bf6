// Bad data and limits: typed outcomes, never an exception, never NaN handed back as a solution.
#include <gtest/gtest.h>

#include <limits>

#include "qp_test_util.hpp"
#include "random_ocp_qp.hpp"
#include "solver/qp/riccati_qp_solver.hpp"

namespace codrive::solver::test {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

OcpQp testProblem() {
  RandomQpOptions options;
  options.seed = 7;
  return randomOcpQp(OcpQpDims::uniform(10, 4, 2, 2, true), options);
}

void expectNumericalFailure(const OcpQp& qp) {
  RiccatiQpSolver solver(qp.dims);
  OcpQpSolution sol(qp.dims);
  QpStatus status = QpStatus::Solved;
  EXPECT_NO_THROW(status = solver.solve(qp, sol));
  EXPECT_EQ(status, QpStatus::NumericalFailure);
  EXPECT_TRUE(allFinite(sol.x) && allFinite(sol.u) && allFinite(sol.pi));
}

TEST(QpFailure, NanInHessian) {
  OcpQp qp = testProblem();
  qp.Q[3](1, 1) = kNaN;
  expectNumericalFailure(qp);
}

TEST(QpFailure, NanInInitialState) {
  OcpQp qp = testProblem();
  qp.x0[0] = kNaN;
  expectNumericalFailure(qp);
}

TEST(QpFailure, InfinityInDynamics) {
  OcpQp qp = testProblem();
  qp.B[5](0, 0) = std::numeric_limits<double>::infinity();
  expectNumericalFailure(qp);
}

TEST(QpFailure, NanBound) {
  OcpQp qp = testProblem();
  qp.ubu[2][1] = kNaN;
  expectNumericalFailure(qp);
}

TEST(QpFailure, NegativeSoftPenalty) {
  OcpQp qp = testProblem();
  qp.soft_g[4].quad_lower[0] = -1.0;
  expectNumericalFailure(qp);
}

TEST(QpFailure, ResizedDataIsRejected) {
  OcpQp qp = testProblem();
  qp.A[2].resize(3, 3);
  expectNumericalFailure(qp);
}

TEST(QpFailure, IndefiniteHessianIsReported) {
  OcpQp qp = testProblem();
  for (auto& R : qp.R) R = -10.0 * Eigen::MatrixXd::Identity(R.rows(), R.cols());
  for (int k = 0; k <= qp.dims.N; ++k) {  // no bounds to hold a concave problem
    qp.lbu[k].setConstant(-std::numeric_limits<double>::infinity());
    qp.ubu[k].setConstant(std::numeric_limits<double>::infinity());
    qp.lg[k].setConstant(-std::numeric_limits<double>::infinity());
    qp.ug[k].setConstant(std::numeric_limits<double>::infinity());
  }
  expectNumericalFailure(qp);
}

TEST(QpFailure, IterationLimit) {
  const OcpQp qp = testProblem();
  QpSettings settings;
  settings.max_iterations = 2;
  RiccatiQpSolver solver(qp.dims, settings);
  OcpQpSolution sol(qp.dims);
  EXPECT_EQ(solver.solve(qp, sol), QpStatus::MaxIterations);
  EXPECT_EQ(solver.stats().iterations, 2);
  EXPECT_TRUE(allFinite(sol.x) && allFinite(sol.u));
}

TEST(QpFailure, DeadlineReturnsTheBestIterate) {
  const OcpQp qp = testProblem();
  for (const SolveClock clock : {SolveClock::ThreadCpu, SolveClock::Steady}) {
    QpSettings settings;
    settings.time_limit_s = 0.0;  // passed before the first iteration
    settings.clock = clock;
    RiccatiQpSolver solver(qp.dims, settings);
    OcpQpSolution sol(qp.dims);
    EXPECT_EQ(solver.solve(qp, sol), QpStatus::Deadline);
    EXPECT_STREQ(toString(solver.stats().status), "deadline");
    EXPECT_EQ(solver.stats().iterations, 0);
    EXPECT_TRUE(allFinite(sol.x) && allFinite(sol.u) && allFinite(sol.pi));
  }
  // A deadline that is never reached changes nothing: the same solution as without one.
  QpSettings generous;
  generous.time_limit_s = 1e3;
  RiccatiQpSolver with_deadline(qp.dims, generous), without(qp.dims);
  OcpQpSolution a(qp.dims), b(qp.dims);
  ASSERT_EQ(with_deadline.solve(qp, a), QpStatus::Solved);
  ASSERT_EQ(without.solve(qp, b), QpStatus::Solved);
  EXPECT_EQ(maxDifference(a.u, b.u), 0.0);
}

TEST(QpFailure, BadDimensionsThrowAtConstruction) {
  OcpQpDims dims = OcpQpDims::uniform(5, 2, 1, 0);
  dims.nx.pop_back();
  EXPECT_THROW(RiccatiQpSolver{dims}, std::invalid_argument);
  EXPECT_THROW(OcpQp{dims}, std::invalid_argument);
}

TEST(QpFailure, StatsAreFilled) {
  const OcpQp qp = testProblem();
  RiccatiQpSolver solver(qp.dims);
  OcpQpSolution sol(qp.dims);
  ASSERT_EQ(solver.solve(qp, sol), QpStatus::Solved);
  const QpStats& s = solver.stats();
  EXPECT_GT(s.iterations, 0);
  EXPECT_GT(s.solve_time_s, 0.0);
  EXPECT_GT(s.riccati_time_s, 0.0);
  EXPECT_LE(s.riccati_time_s, s.solve_time_s);
  EXPECT_LE(s.residuals.complementarity, solver.settings().tol_complementarity);
  EXPECT_STREQ(toString(s.status), "solved");
}

}  // namespace
}  // namespace codrive::solver::test
