// Random OCP-QPs: the Riccati interior-point solver against the dense reference (Ipopt on the
// problem written out as one dense QP, then the exact KKT solve on the active set it found).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dense_qp_reference.hpp"
#include "qp_test_util.hpp"
#include "random_ocp_qp.hpp"
#include "solver/qp/riccati_qp_solver.hpp"

namespace codrive::solver::test {
namespace {

struct Case {
  int N, nx, nu, ng;
  bool fixed_x0;
  double soft_fraction;
  std::uint32_t seed;
};

std::string caseName(const testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return "N" + std::to_string(c.N) + "_nx" + std::to_string(c.nx) + "_nu" + std::to_string(c.nu) +
         "_ng" + std::to_string(c.ng) + (c.fixed_x0 ? "_fixed" : "_free") +
         (c.soft_fraction > 0 ? "_soft" : "") + "_seed" + std::to_string(c.seed);
}

// Number of sides whose multiplier is clearly positive: the test must exercise active bounds.
int activeSides(const OcpQpSolution& sol) {
  int n = 0;
  for (std::size_t k = 0; k < sol.lam_lower.size(); ++k)
    n += (sol.lam_lower[k].array() > 1e-4).count() + (sol.lam_upper[k].array() > 1e-4).count();
  return n;
}

void expectSameOptimum(const OcpQp& qp, int min_active) {
  const DenseSolution ref = referenceSolution(qp);
  ASSERT_TRUE(ref.solved) << "active set of Ipopt's answer does not give a KKT point";
  // Mehrotra's steps alone, and with Gondzio's centrality correctors tried after every step
  QpSettings corrected;
  corrected.centrality_correctors = 2;
  for (const QpSettings& settings : {QpSettings{}, corrected}) {
    SCOPED_TRACE(settings.centrality_correctors ? "centrality correctors" : "Mehrotra only");
    RiccatiQpSolver solver(qp.dims, settings);
    OcpQpSolution sol(qp.dims);
    const QpStatus status = solver.solve(qp, sol);
    ASSERT_EQ(status, QpStatus::Solved) << solver.stats().message;

    const double f = objective(qp, sol);
    EXPECT_NEAR(f, ref.objective, 1e-6 * std::max(1.0, std::abs(ref.objective)));
    const double scale = std::max({1.0, maxNorm(ref.x), maxNorm(ref.u)});
    EXPECT_LT(maxDifference(sol.x, ref.x), 1e-6 * scale);
    EXPECT_LT(maxDifference(sol.u, ref.u), 1e-6 * scale);
    EXPECT_GE(activeSides(sol), min_active);
    EXPECT_LT(solver.stats().iterations, 40);
    // Feasibility of the returned point in the original data.
    for (int k = 0; k < qp.dims.N; ++k) {
      const Eigen::VectorXd next = qp.A[k] * sol.x[k] + qp.B[k] * sol.u[k] + qp.b[k];
      EXPECT_LT((next - sol.x[k + 1]).lpNorm<Eigen::Infinity>(), 1e-7 * scale);
    }
  }
}

class RandomQpVsIpopt : public testing::TestWithParam<Case> {};

TEST_P(RandomQpVsIpopt, SameOptimumAsDenseReference) {
  const Case c = GetParam();
  const OcpQpDims dims = OcpQpDims::uniform(c.N, c.nx, c.nu, c.ng, c.fixed_x0);
  RandomQpOptions options;
  options.soft_fraction = c.soft_fraction;
  options.seed = c.seed;
  expectSameOptimum(randomOcpQp(dims, options), 1);
}

INSTANTIATE_TEST_SUITE_P(
    Sizes, RandomQpVsIpopt,
    testing::Values(Case{5, 2, 1, 0, true, 0.0, 1}, Case{5, 3, 2, 2, false, 0.0, 2},
                    Case{5, 4, 1, 1, true, 0.0, 3}, Case{20, 5, 2, 0, true, 0.0, 4},
                    Case{20, 6, 3, 4, false, 0.0, 5}, Case{20, 8, 3, 2, true, 0.0, 6},
                    Case{40, 7, 3, 6, true, 0.0, 7}, Case{40, 8, 2, 0, false, 0.0, 8},
                    Case{40, 4, 3, 3, true, 0.0, 9}, Case{5, 3, 2, 2, true, 0.4, 10},
                    Case{20, 6, 3, 4, false, 0.4, 11}, Case{40, 7, 3, 6, true, 0.3, 12}),
    caseName);

TEST(RandomQpVsIpopt, OnlyInputBoundsAndGeneralRows) {
  RandomQpOptions options;
  options.box_x = false;
  options.seed = 21;
  expectSameOptimum(randomOcpQp(OcpQpDims::uniform(20, 6, 3, 3, true), options), 1);
}

TEST(RandomQpVsIpopt, StageDependentSizes) {
  OcpQpDims dims;
  dims.N = 12;
  for (int k = 0; k <= dims.N; ++k) {
    dims.nx.push_back(3 + k % 3);
    dims.nu.push_back(k == dims.N ? 1 : 1 + k % 2);  // an input on the last stage too
    dims.ng.push_back(k % 4 == 0 ? 0 : 2);
  }
  dims.fixed_initial_state = false;
  RandomQpOptions options;
  options.seed = 22;
  options.soft_fraction = 0.2;
  expectSameOptimum(randomOcpQp(dims, options), 1);
}

TEST(RandomQpVsIpopt, UnconstrainedFreeInitialState) {
  RandomQpOptions options;
  options.box_x = options.box_u = false;
  options.seed = 23;
  expectSameOptimum(randomOcpQp(OcpQpDims::uniform(20, 5, 2, 0, false), options), 0);
}

}  // namespace
}  // namespace codrive::solver::test
