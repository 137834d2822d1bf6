// codrive's interior-point NLP solver on small OCPs whose optimum is known: a bounded LQR against
// Ipopt and against its unconstrained closed form, a periodic problem that rides its state bound,
// a nonlinear periodic problem, an input fixed by its bounds, an infeasible problem and an
// iteration limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "solver/nlp/ipopt_ocp_solver.hpp"
#include "solver/ocp_ipm/ocp_ipm_solver.hpp"

namespace codrive::solver {
namespace {

/// x_{k+1} = a x_k + b u_k (scalar), cost q (x - x_ref)^2 + r u^2 + w x per stage, bounds on x
/// and u, an optional path row g = x + u within [g_lo, g_hi], optionally a sin(x) term in the
/// dynamics (so the Hessian has a multiplier part).
struct ScalarOcp : OcpNlp {
  int N = 10;
  bool is_periodic = false;
  double a = 1.0, b = 1.0, q = 1.0, r = 1.0, w = 0.0, x_ref = 0.0, nonlinear = 0.0;
  double x_lo = -1e20, x_hi = 1e20, u_lo = -1e20, u_hi = 1e20, g_lo = -1e20, g_hi = 1e20;
  double x0 = 1.0;
  bool fix_x0 = false;
  int fix_u_stage = -1;  ///< this stage's input has coinciding bounds at fix_u_value
  double fix_u_value = 0.0;

  int stages() const override { return N; }
  int nx() const override { return 1; }
  int nu() const override { return 1; }
  int ng() const override { return 1; }
  bool periodic() const override { return is_periodic; }
  void stageBounds(int k, Eigen::Ref<Eigen::VectorXd> zl, Eigen::Ref<Eigen::VectorXd> zh, Eigen::Ref<Eigen::VectorXd> gl,
                   Eigen::Ref<Eigen::VectorXd> gh) const override {
    zl << x_lo, u_lo;
    zh << x_hi, u_hi;
    if (k == 0 && fix_x0) zl(0) = zh(0) = x0;
    if (k == fix_u_stage) zl(1) = zh(1) = fix_u_value;
    gl << g_lo;
    gh << g_hi;
  }
  void initialGuess(int, Eigen::Ref<Eigen::VectorXd> z) const override { z << 0.0, 0.0; }
  void evalStage(int, const Eigen::VectorXd& z, double& cost, Eigen::Ref<Eigen::VectorXd> next,
                 Eigen::Ref<Eigen::VectorXd> g) const override {
    const double x = z(0), u = z(1);
    cost = q * (x - x_ref) * (x - x_ref) + r * u * u + w * x;
    next << a * x + b * u + nonlinear * std::sin(x);
    g << x + u;
  }
  void evalStageJacobian(int, const Eigen::VectorXd& z, Eigen::Ref<Eigen::VectorXd> grad, Eigen::Ref<Eigen::MatrixXd> jn,
                         Eigen::Ref<Eigen::MatrixXd> jg) const override {
    const double x = z(0), u = z(1);
    grad << 2.0 * q * (x - x_ref) + w, 2.0 * r * u;
    jn << a + nonlinear * std::cos(x), b;
    jg << 1.0, 1.0;
  }
  void evalStageHessian(int, const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lam_next,
                        const Eigen::VectorXd&, Eigen::Ref<Eigen::MatrixXd> h) const override {
    h << sigma * 2.0 * q - lam_next(0) * nonlinear * std::sin(z(0)), 0.0, 0.0, sigma * 2.0 * r;
  }
};

OcpIpmSettings quiet() {
  OcpIpmSettings s;
  s.threads = 1;
  if (std::getenv("CODRIVE_IPM_PRINT")) s.print_level = 1;
  return s;
}

TEST(OcpIpm, UnconstrainedLqrMatchesTheRiccatiClosedForm) {
  ScalarOcp p;
  p.fix_x0 = true;
  const OcpIpmResult r = solveWithOcpIpm(p, quiet());
  ASSERT_EQ(r.status, OcpIpmStatus::kOptimal) << statusName(r.status);
  // Scalar discrete Riccati, backwards from the free last state (no terminal cost).
  std::vector<double> gain(p.N);
  double P = 0.0;
  for (int k = p.N - 1; k >= 0; --k) {
    gain[k] = -P * p.b * p.a / (p.r + P * p.b * p.b);
    P = p.q + p.a * p.a * P - P * P * p.a * p.a * p.b * p.b / (p.r + P * p.b * p.b);
  }
  double x = p.x0;
  for (int k = 0; k < p.N; ++k) {
    EXPECT_NEAR(r.z[k](0), x, 1e-6) << k;
    EXPECT_NEAR(r.z[k](1), gain[k] * x, 1e-6) << k;
    x = p.a * x + p.b * gain[k] * x;
  }
  EXPECT_NEAR(r.x_terminal(0), x, 1e-6);
}

TEST(OcpIpm, BoundedLqrMatchesIpopt) {
  ScalarOcp p;
  p.fix_x0 = true;
  p.x0 = 3.0;
  p.a = 1.2;
  p.u_lo = -0.8;  // the unconstrained optimum brakes harder early on
  p.g_lo = 0.3;   // and x + u >= 0.3 holds the state up later
  const OcpIpmResult r = solveWithOcpIpm(p, quiet());
  const IpoptOcpResult ref = solveWithIpopt(p);
  ASSERT_EQ(r.status, OcpIpmStatus::kOptimal) << statusName(r.status);
  ASSERT_TRUE(ref.optimal) << ref.status;
  EXPECT_NEAR(r.objective, ref.objective, 1e-6 * std::abs(ref.objective));
  int active = 0;
  for (int k = 0; k < p.N; ++k) {
    EXPECT_NEAR(r.z[k](0), ref.z[k](0), 1e-5) << k;
    EXPECT_NEAR(r.z[k](1), ref.z[k](1), 1e-5) << k;
    active += std::abs(r.z[k](1) - p.u_lo) < 1e-6 || std::abs(r.z[k](0) + r.z[k](1) - p.g_lo) < 1e-6;
  }
  EXPECT_GT(active, 0) << "the bounds should bind";
  EXPECT_LE(r.max_constraint_violation, 1e-7);
}

TEST(OcpIpm, FixedInputStaysAtItsValueAndTheRestMatchesIpopt) {
  // An input whose bounds coincide is pinned to its value (to its gradient / 1e6), and the other
  // stages answer it as Ipopt's make_parameter does. The problem is an LQR: the pin must not cost
  // the Newton steps their accuracy (a few iterations).
  ScalarOcp p;
  p.fix_x0 = true;
  p.x0 = 2.0;
  p.fix_u_stage = 3;
  p.fix_u_value = 0.5;  // pushes the state away from x_ref = 0, which the other inputs make good
  const OcpIpmResult r = solveWithOcpIpm(p, quiet());
  const IpoptOcpResult ref = solveWithIpopt(p);
  ASSERT_EQ(r.status, OcpIpmStatus::kOptimal) << statusName(r.status);
  ASSERT_TRUE(ref.optimal) << ref.status;
  EXPECT_NEAR(r.z[3](1), 0.5, 1e-5);
  EXPECT_LE(r.iterations, 15);
  EXPECT_NEAR(r.objective, ref.objective, 1e-6 * std::abs(ref.objective));  // the pin gives 4e-6 in u
  for (int k = 0; k < p.N; ++k) {
    EXPECT_NEAR(r.z[k](0), ref.z[k](0), 1e-5) << k;
    EXPECT_NEAR(r.z[k](1), ref.z[k](1), 1e-5) << k;
  }
}

TEST(OcpIpm, PeriodicProblemRidesItsStateBound) {
  // min sum u^2 - x with x <= 1 and a closed loop: x = 1 and u = 0 at every stage.
  ScalarOcp p;
  p.is_periodic = true;
  p.q = 0.0;
  p.w = -1.0;
  p.x_hi = 1.0;
  const OcpIpmResult r = solveWithOcpIpm(p, quiet());
  ASSERT_EQ(r.status, OcpIpmStatus::kOptimal) << statusName(r.status);
  for (int k = 0; k < p.N; ++k) {
    EXPECT_NEAR(r.z[k](0), 1.0, 1e-6);
    EXPECT_NEAR(r.z[k](1), 0.0, 1e-6);
  }
  EXPECT_NEAR(r.objective, -p.N, 1e-6);
}

TEST(OcpIpm, NonlinearPeriodicProblemMatchesIpopt) {
  ScalarOcp p;
  p.is_periodic = true;
  p.N = 40;
  p.a = 0.5;
  p.nonlinear = 0.4;
  p.x_ref = 2.0;
  p.u_hi = 0.5;
  p.g_hi = 2.2;
  const OcpIpmResult r = solveWithOcpIpm(p, quiet());
  const IpoptOcpResult ref = solveWithIpopt(p);
  ASSERT_EQ(r.status, OcpIpmStatus::kOptimal) << statusName(r.status);
  ASSERT_TRUE(ref.optimal) << ref.status;
  EXPECT_NEAR(r.objective, ref.objective, 1e-6 * std::abs(ref.objective));
  for (int k = 0; k < p.N; ++k) EXPECT_NEAR(r.z[k](0), ref.z[k](0), 1e-5) << k;
  EXPECT_NEAR(r.z[0](0), p.a * r.z[p.N - 1](0) + p.b * r.z[p.N - 1](1) + p.nonlinear * std::sin(r.z[p.N - 1](0)), 1e-7)
      << "the lap closes";
}

TEST(OcpIpm, InfeasibleProblemIsReportedAsSuch) {
  ScalarOcp p;
  p.x_hi = 1.0;
  p.u_hi = 0.5;
  p.g_lo = 2.0;  // x + u >= 2 cannot hold with x <= 1, u <= 0.5
  OcpIpmSettings s = quiet();
  s.max_iterations = 500;
  const OcpIpmResult r = solveWithOcpIpm(p, s);
  EXPECT_EQ(r.status, OcpIpmStatus::kInfeasible) << statusName(r.status) << " after " << r.iterations;
  EXPECT_FALSE(r.optimal);
  EXPECT_GT(r.max_constraint_violation, 0.4);
  EXPECT_EQ(r.worst.kind, OcpIpmResult::Violation::Kind::kPathConstraint);
}

TEST(OcpIpm, IterationLimitIsReported) {
  ScalarOcp p;
  p.fix_x0 = true;
  p.x0 = 3.0;
  p.u_lo = -0.8;
  OcpIpmSettings s = quiet();
  s.max_iterations = 2;
  const OcpIpmResult r = solveWithOcpIpm(p, s);
  EXPECT_EQ(r.status, OcpIpmStatus::kMaxIterations);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_STREQ(statusName(r.status), "max_iterations");
}

}  // namespace
}  // namespace codrive::solver
