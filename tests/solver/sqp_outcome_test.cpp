// The SQP's typed outcomes on a double integrator (position, speed; acceleration input): a
// converged solve, and one each stopped by the QP's iteration limit, by the deadline, and by
// hard constraints no input can meet. Only the first counts as a success. Also the violation
// it reports when the speed limit is soft and cannot be met.
#include <gtest/gtest.h>

#include <vector>

#include "solver/sqp/sqp_solver.hpp"

namespace codrive::solver::test {
namespace {

constexpr double kDt_s = 0.1;

/// min sum (p - 1)^2 + 0.1 a^2,  p' = v, v' = a,  |a| <= 1,  v <= v_max (hard) from stage 1.
class DoubleIntegrator : public OcpNlp {
 public:
  explicit DoubleIntegrator(double v_max_mps) : v_max_mps_(v_max_mps) {}
  int stages() const override { return 20; }
  int nx() const override { return 2; }
  int nu() const override { return 1; }
  int ng() const override { return 1; }
  bool periodic() const override { return false; }
  void stageBounds(int k, Eigen::Ref<Eigen::VectorXd> z_lo, Eigen::Ref<Eigen::VectorXd> z_hi,
                   Eigen::Ref<Eigen::VectorXd> g_lo, Eigen::Ref<Eigen::VectorXd> g_hi) const override {
    z_lo << -1e20, -1e20, -1.0;
    z_hi << 1e20, 1e20, 1.0;
    if (k == 0) z_lo.head(2) = z_hi.head(2) = Eigen::Vector2d::Zero();  // at rest at the origin
    g_lo(0) = -1e20;
    g_hi(0) = k == 0 ? 1e20 : v_max_mps_;
  }
  void terminalBounds(Eigen::Ref<Eigen::VectorXd> x_lo, Eigen::Ref<Eigen::VectorXd> x_hi) const override {
    x_lo.setConstant(-1e20);
    x_hi.setConstant(1e20);
  }
  void initialGuess(int, Eigen::Ref<Eigen::VectorXd> z) const override { z.setZero(); }
  void evalStage(int, const Eigen::VectorXd& z, double& cost, Eigen::Ref<Eigen::VectorXd> next,
                 Eigen::Ref<Eigen::VectorXd> g) const override {
    cost = (z(0) - 1.0) * (z(0) - 1.0) + 0.1 * z(2) * z(2);
    next << z(0) + kDt_s * z(1), z(1) + kDt_s * z(2);
    g(0) = z(1);
  }
  void evalStageJacobian(int, const Eigen::VectorXd& z, Eigen::Ref<Eigen::VectorXd> cost_grad,
                         Eigen::Ref<Eigen::MatrixXd> jac_next, Eigen::Ref<Eigen::MatrixXd> jac_g) const override {
    cost_grad << 2.0 * (z(0) - 1.0), 0.0, 0.2 * z(2);
    jac_next << 1.0, kDt_s, 0.0, 0.0, 1.0, kDt_s;
    jac_g << 0.0, 1.0, 0.0;
  }
  void evalStageHessian(int, const Eigen::VectorXd&, double sigma, const Eigen::VectorXd&, const Eigen::VectorXd&,
                        Eigen::Ref<Eigen::MatrixXd> hess) const override {
    hess.setZero();
    hess(0, 0) = 2.0 * sigma;
    hess(2, 2) = 0.2 * sigma;
  }

 private:
  double v_max_mps_;
};

/// The same with the speed limit soft: violating it by e costs 10 e + 50 e^2.
class SoftSpeedLimit : public DoubleIntegrator {
 public:
  using DoubleIntegrator::DoubleIntegrator;
  void softPenalty(int, Eigen::Ref<Eigen::VectorXd> lin, Eigen::Ref<Eigen::VectorXd> quad) const override {
    lin.setConstant(10.0);
    quad.setConstant(100.0);
  }
};

struct SqpRun {
  SqpStatus status;
  std::vector<Eigen::VectorXd> z;
  SqpStats stats;
};

SqpRun solve(const OcpNlp& problem, SqpSettings settings) {
  settings.hessian_floor = 1e-6;
  SqpSolver sqp(problem, settings);
  SqpRun run{SqpStatus::NonFinite, std::vector<Eigen::VectorXd>(problem.stages(), Eigen::VectorXd::Zero(3)), {}};
  Eigen::VectorXd xt = Eigen::VectorXd::Zero(2);
  run.status = sqp.solve(problem, run.z, xt);
  run.stats = sqp.stats();
  return run;
}

SqpSettings converging() {
  SqpSettings s;
  s.max_iterations = 10;
  s.time_limit_s = 10.0;
  return s;
}

TEST(SqpOutcome, ConvergesOnALinearQuadraticProblem) {
  const SqpRun run = solve(DoubleIntegrator(0.5), converging());
  EXPECT_EQ(run.status, SqpStatus::Converged);
  EXPECT_TRUE(succeeded(run.status));
  EXPECT_EQ(run.stats.qp_status, QpStatus::Solved);
  // the speed limit holds and the car has moved towards p = 1
  for (int k = 1; k < 20; ++k) EXPECT_LE(run.z[k](1), 0.5 + 1e-6) << "stage " << k;
  EXPECT_GT(run.z[19](0), 0.3);
}

TEST(SqpOutcome, ViolationIsTheQpsLargestSoftSlackAndNoneWhereTheRowsHold) {
  const SqpRun hard = solve(DoubleIntegrator(0.5), converging());
  EXPECT_EQ(hard.stats.max_violation, 0.0);
  EXPECT_EQ(hard.stats.violated_stage, -1);
  // v <= -5 m/s cannot be met (above): soft, the limit is exceeded by at least 4.9 m/s from
  // stage 1, most where the speed is largest, and the row is named
  const SqpRun soft = solve(SoftSpeedLimit(-5.0), converging());
  ASSERT_TRUE(succeeded(soft.status)) << toString(soft.status);
  double worst = 0.0;
  int worst_stage = -1;
  for (int k = 1; k < 20; ++k)
    if (soft.z[k](1) + 5.0 > worst) worst = soft.z[k](1) + 5.0, worst_stage = k;
  EXPECT_GT(worst, 4.9);
  EXPECT_NEAR(soft.stats.max_violation, worst, 1e-6) << "the problem is linear: first order is exact";
  EXPECT_EQ(soft.stats.violated_stage, worst_stage);
  EXPECT_EQ(soft.stats.violated_row, 0);
}

TEST(SqpOutcome, QpIterationLimitIsNoSuccess) {
  SqpSettings s = converging();
  s.qp.max_iterations = 1;
  const SqpRun run = solve(DoubleIntegrator(0.5), s);
  EXPECT_EQ(run.status, SqpStatus::QpIterationLimit);
  EXPECT_FALSE(succeeded(run.status));
  EXPECT_EQ(run.stats.qp_status, QpStatus::MaxIterations);
  EXPECT_STREQ(toString(run.status), "qp_iteration_limit");
  for (const Eigen::VectorXd& z : run.z) EXPECT_EQ(z.cwiseAbs().maxCoeff(), 0.0) << "no step is taken";
}

TEST(SqpOutcome, ExhaustedBudgetStopsAtTheDeadline) {
  SqpSettings s = converging();
  s.time_limit_s = 0.0;  // nothing left for the first QP
  const SqpRun run = solve(DoubleIntegrator(0.5), s);
  EXPECT_EQ(run.status, SqpStatus::QpDeadline);
  EXPECT_FALSE(succeeded(run.status));
  EXPECT_EQ(run.stats.qp_status, QpStatus::Deadline);
  EXPECT_EQ(run.stats.qp_iterations, 0);
}

TEST(SqpOutcome, UnreachableSpeedLimitIsInfeasible) {
  // v <= -5 m/s from stage 1, but one stage of |a| <= 1 m/s^2 reaches -0.1 m/s at most
  const SqpRun run = solve(DoubleIntegrator(-5.0), converging());
  EXPECT_EQ(run.status, SqpStatus::Infeasible);
  EXPECT_FALSE(succeeded(run.status));
  EXPECT_EQ(run.stats.qp_status, QpStatus::Infeasible);
}

TEST(SqpOutcome, EveryOutcomeHasAName) {
  for (int i = 0; i < kSqpStatusCount; ++i) EXPECT_STRNE(toString(static_cast<SqpStatus>(i)), "unknown");
}

}  // namespace
}  // namespace codrive::solver::test
