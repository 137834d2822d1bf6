// solve() must not touch the heap: counts calls of the global operator new around it. The NLP
// solver allocates only in setup and when it writes its result, never per iteration.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <cmath>

#include "random_ocp_qp.hpp"
#include "solver/ocp_ipm/ocp_ipm_solver.hpp"
#include "solver/qp/riccati_qp_solver.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace codrive::solver::test {
namespace {

TEST(QpAllocation, SolveDoesNotAllocate) {
  for (const bool fixed : {true, false}) {
    const OcpQpDims dims = OcpQpDims::uniform(40, 7, 3, 6, fixed);
    RandomQpOptions options;
    options.seed = 31;
    options.soft_fraction = 0.3;
    const OcpQp qp = randomOcpQp(dims, options);
    QpSettings settings;
    settings.warm_start = true;
    RiccatiQpSolver solver(dims, settings);
    OcpQpSolution sol(dims);
    const long before = g_allocations.load();
    const QpStatus status = solver.solve(qp, sol);
    const char* message = solver.stats().message;
    const QpStatus again = solver.solve(qp, sol);
    const long after = g_allocations.load();
    EXPECT_EQ(status, QpStatus::Solved) << message;
    EXPECT_EQ(again, QpStatus::Solved) << solver.stats().message;
    EXPECT_EQ(after - before, 0) << (fixed ? "fixed" : "free") << " initial state";
  }
}

/// A small periodic OCP with bounds and a path row: x+ = x + 0.1 (u - sin x), cost (x - 1)^2 + u^2.
struct SmallPeriodicOcp : OcpNlp {
  int stages() const override { return 30; }
  int nx() const override { return 1; }
  int nu() const override { return 1; }
  int ng() const override { return 1; }
  bool periodic() const override { return true; }
  void stageBounds(int, Eigen::Ref<Eigen::VectorXd> zl, Eigen::Ref<Eigen::VectorXd> zh, Eigen::Ref<Eigen::VectorXd> gl,
                   Eigen::Ref<Eigen::VectorXd> gh) const override {
    zl << -2.0, -0.5;
    zh << 0.8, 0.5;
    gl << -1e20;
    gh << 1.0;
  }
  void initialGuess(int, Eigen::Ref<Eigen::VectorXd> z) const override { z << 0.0, 0.0; }
  void evalStage(int, const Eigen::VectorXd& z, double& cost, Eigen::Ref<Eigen::VectorXd> next,
                 Eigen::Ref<Eigen::VectorXd> g) const override {
    cost = (z(0) - 1.0) * (z(0) - 1.0) + z(1) * z(1);
    next(0) = z(0) + 0.1 * (z(1) - std::sin(z(0)));
    g(0) = z(0) + z(1);
  }
  void evalStageJacobian(int, const Eigen::VectorXd& z, Eigen::Ref<Eigen::VectorXd> grad, Eigen::Ref<Eigen::MatrixXd> jn,
                         Eigen::Ref<Eigen::MatrixXd> jg) const override {
    grad << 2.0 * (z(0) - 1.0), 2.0 * z(1);
    jn << 1.0 - 0.1 * std::cos(z(0)), 0.1;
    jg << 1.0, 1.0;
  }
  void evalStageHessian(int, const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lam_next,
                        const Eigen::VectorXd&, Eigen::Ref<Eigen::MatrixXd> h) const override {
    h << 2.0 * sigma + 0.1 * lam_next(0) * std::sin(z(0)), 0.0, 0.0, 2.0 * sigma;
  }
};

TEST(OcpIpmAllocation, IterationsDoNotAllocate) {
  const SmallPeriodicOcp problem;
  OcpIpmSettings settings;
  settings.threads = 1;  // a thread of the parallel evaluation is an allocation of its own
  auto allocationsWithIterations = [&](int iterations, OcpIpmResult& r) {
    settings.max_iterations = iterations;
    OcpIpmSolver solver(problem, settings);
    const long before = g_allocations.load();
    r = solver.solve();
    return g_allocations.load() - before;
  };
  OcpIpmResult few, many;
  const long a = allocationsWithIterations(2, few);
  const long b = allocationsWithIterations(6, many);
  EXPECT_EQ(few.status, OcpIpmStatus::kMaxIterations);
  EXPECT_EQ(many.iterations, 6) << statusName(many.status);
  EXPECT_EQ(a, b) << "allocations grow with the iterations";
}

}  // namespace
}  // namespace codrive::solver::test
