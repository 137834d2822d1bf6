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

  // The MPC's tolerances stop with ~1e-7 complementarity on each of ~2000 pairs: the objective
  // is then within ~1e-5 and the inputs within ~1e-4 (relative) of the optimum.
  RiccatiQpSolver mpc(qp.dims, planning::loadMpcSettings(std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml").sqp.qp);
  ASSERT_EQ(mpc.solve(qp, sol), QpStatus::Solved) << mpc.stats().message;
  EXPECT_LE(mpc.stats().iterations, 30);
  expectNear(qp, sol, ref, 3e-5, 1e-4, "MPC settings");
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
