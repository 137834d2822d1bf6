// QPs dumped from the MPC-Curv closed loop (N = 40, nx = 7, nu = 3, ng = 14, soft general rows,
// box bounds, fixed x0), solved with the MPC's QP settings (config/mpc.yaml's solver section), against the
// dense reference (Ipopt on the QP with the soft sides as slack variables, then the exact solve on
// the active set it found).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "dense_qp_reference.hpp"
#include "qp_test_util.hpp"
#include "solver/qp/ocp_qp_io.hpp"
#include "planning/mpc_settings.hpp"
#include "solver/qp/riccati_qp_solver.hpp"

namespace codrive::solver::test {
namespace {

class MpcQpDump : public testing::TestWithParam<std::string> {};

// Distance of a solution to the reference: objective and primal trajectories.
void expectNear(const OcpQp& qp, const OcpQpSolution& sol, const DenseSolution& ref,
                double objective_tol, double primal_tol, const char* what) {
  const double f = objective(qp, sol);
  EXPECT_NEAR(f, ref.objective, objective_tol * std::max(1.0, std::abs(ref.objective))) << what;
  const double scale = std::max({1.0, maxNorm(ref.x), maxNorm(ref.u)});
  EXPECT_LT(maxDifference(sol.x, ref.x), primal_tol * scale) << what;
  EXPECT_LT(maxDifference(sol.u, ref.u), primal_tol * scale) << what;
  for (int k = 0; k < qp.dims.N; ++k) {
    const Eigen::VectorXd next = qp.A[k] * sol.x[k] + qp.B[k] * sol.u[k] + qp.b[k];
    EXPECT_LT((next - sol.x[k + 1]).lpNorm<Eigen::Infinity>(), 1e-6 * scale) << what << " stage " << k;
  }
}

TEST_P(MpcQpDump, MatchesDenseReference) {
  const OcpQp qp = readOcpQp(std::string(CODRIVE_DATA_DIR) + "/tests/solver/data/" + GetParam());
  ASSERT_EQ(qp.dims.N, 40);
  ASSERT_EQ(qp.dims.ng[0], 14);
  const DenseSolution ref = referenceSolution(qp);
  ASSERT_TRUE(ref.solved) << "active set of Ipopt's answer does not give a KKT point";

  // Default (tight) tolerances: the optimum itself.
  RiccatiQpSolver tight(qp.dims);
  OcpQpSolution sol(qp.dims);
  ASSERT_EQ(tight.solve(qp, sol), QpStatus::Solved) << tight.stats().message;
  expectNear(qp, sol, ref, 1e-6, 1e-5, "default settings");

  // The MPC's tolerances stop with ~1e-5 complementarity on each of ~2000 pairs: the objective
  // is then within the duality gap (~6e-4: the pairs' products, ~3e-7 on average) and the
  // trajectories within ~2e-3 (relative) of the optimum.
  RiccatiQpSolver mpc(qp.dims, planning::loadMpcSettings(std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml").sqp.qp);
  ASSERT_EQ(mpc.solve(qp, sol), QpStatus::Solved) << mpc.stats().message;
  EXPECT_LE(mpc.stats().iterations, 30);
  expectNear(qp, sol, ref, 2e-3, 5e-3, "MPC settings");
}

// A QP from FSG 2023 in which one track edge at two consecutive stages (nearly dependent rows)
// trades which of the two is active: every Mehrotra step is cut short by that pair, which
// alone keeps the complementarity from converging. Gondzio's corrector (the MPC's settings)
// re-centres it; the solution is the one of a solve without it.
TEST(MpcQpDegenerate, CentralityCorrectorEndsTheStallOfTwoNearlyDependentRows) {
  const OcpQp qp = readOcpQp(std::string(CODRIVE_DATA_DIR) + "/tests/solver/data/mpc_qp_track_edge_stall.txt");
  QpSettings settings = planning::loadMpcSettings(std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml").sqp.qp;
  ASSERT_GE(settings.centrality_correctors, 1);
  settings.max_iterations = 300;
  RiccatiQpSolver corrected(qp.dims, settings);
  OcpQpSolution with(qp.dims);
  ASSERT_EQ(corrected.solve(qp, with), QpStatus::Solved) << corrected.stats().message;
  EXPECT_LE(corrected.stats().iterations, 25);

  settings.centrality_correctors = 0;
  RiccatiQpSolver mehrotra(qp.dims, settings);
  OcpQpSolution without(qp.dims);
  ASSERT_EQ(mehrotra.solve(qp, without), QpStatus::Solved) << mehrotra.stats().message;
  EXPECT_GT(mehrotra.stats().iterations, 40) << "the dump no longer shows the stall";
  const double scale = std::max({1.0, maxNorm(without.x), maxNorm(without.u)});
  EXPECT_LT(maxDifference(with.u, without.u), 1e-3 * scale);  // both within ~5e-4 of the optimum
  EXPECT_LT(maxDifference(with.x, without.x), 1e-3 * scale);
  EXPECT_NEAR(objective(qp, with), objective(qp, without), 2e-3 * std::max(1.0, std::abs(objective(qp, without))));
}

INSTANTIATE_TEST_SUITE_P(Dumps, MpcQpDump,
                         testing::Values("mpc_qp_corner.txt", "mpc_qp_standing_start.txt",
                                         "mpc_qp_straight.txt"),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param.substr(0, info.param.find('.'));
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

}  // namespace
}  // namespace codrive::solver::test
