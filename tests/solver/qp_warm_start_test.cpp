// Warm start: the solution of a slightly different problem (the previous MPC tick) is a better
// starting point than the cold start.
#include <gtest/gtest.h>

#include <random>

#include "random_ocp_qp.hpp"
#include "solver/qp/riccati_qp_solver.hpp"

namespace codrive::solver::test {
namespace {

void perturb(OcpQp& qp, double size, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, size);
  for (int i = 0; i < qp.x0.size(); ++i) qp.x0[i] += normal(rng);
  for (auto& q : qp.q)
    for (int i = 0; i < q.size(); ++i) q[i] += normal(rng);
  for (auto& b : qp.b)
    for (int i = 0; i < b.size(); ++i) b[i] += 0.1 * normal(rng);
}

TEST(QpWarmStart, FewerIterationsFromANearbySolution) {
  const OcpQpDims dims = OcpQpDims::uniform(40, 7, 3, 6, true);
  int cold_total = 0, warm_total = 0;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    RandomQpOptions options;
    options.seed = 100 + seed;
    options.soft_fraction = 0.2;
    const OcpQp previous = randomOcpQp(dims, options);
    OcpQp current = previous;
    perturb(current, 1e-3, seed);

    RiccatiQpSolver cold(dims);
    OcpQpSolution cold_sol(dims);
    ASSERT_EQ(cold.solve(current, cold_sol), QpStatus::Solved);

    QpSettings warm_settings;
    warm_settings.warm_start = true;
    RiccatiQpSolver warm(dims, warm_settings);
    OcpQpSolution warm_sol(dims);
    RiccatiQpSolver first(dims);
    ASSERT_EQ(first.solve(previous, warm_sol), QpStatus::Solved);
    ASSERT_EQ(warm.solve(current, warm_sol), QpStatus::Solved);

    EXPECT_LT(warm.stats().iterations, cold.stats().iterations) << "seed " << seed;
    cold_total += cold.stats().iterations;
    warm_total += warm.stats().iterations;
    for (int k = 0; k <= dims.N; ++k)
      EXPECT_LT((warm_sol.x[k] - cold_sol.x[k]).lpNorm<Eigen::Infinity>(), 1e-6);
  }
  RecordProperty("cold_iterations", cold_total);
  RecordProperty("warm_iterations", warm_total);
}

}  // namespace
}  // namespace codrive::solver::test
