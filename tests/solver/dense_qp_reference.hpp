#pragma once
// Independent reference for the OCP-QP solver: the OCP-QP written out as one dense QP over all
// stages (soft sides as explicit slack variables) and solved by Ipopt.
//   min 1/2 v^T H v + c^T v   s.t.  lv <= v <= uv,  lc <= J v <= uc
#include <vector>

#include <Eigen/Dense>

#include "solver/qp/ocp_qp.hpp"

namespace codrive::solver::test {

struct DenseQp {
  Eigen::MatrixXd H, J;
  Eigen::VectorXd c, lv, uv, lc, uc;
  std::vector<int> x_offset, u_offset;  ///< where x_k, u_k sit in v

  double objective(const Eigen::VectorXd& v) const { return 0.5 * v.dot(H * v) + c.dot(v); }
};

DenseQp denseFromOcp(const OcpQp& qp);

struct DenseSolution {
  bool solved = false;
  Eigen::VectorXd v;
  double objective = 0.0;
  std::vector<Eigen::VectorXd> x, u;
};

/// Ipopt to tolerance 1e-11 (banner and output silenced).
DenseSolution solveWithIpopt(const OcpQp& qp);

/// Exact optimum for the active set found at `guess` (bounds within `active_tol`): the KKT
/// system of the equality-constrained QP solved densely (full-pivot LU). `valid` when the result
/// is feasible and its multipliers have the right signs, i.e. it is the QP's optimum.
struct ActiveSetSolution {
  bool valid = false;
  Eigen::VectorXd v;
  double objective = 0.0;
  double max_violation = 0.0, min_multiplier = 0.0;
  int active = 0;
};
ActiveSetSolution solveOnActiveSet(const DenseQp& qp, const Eigen::VectorXd& guess,
                                   double active_tol);

/// Ipopt, then the exact active-set solve at its answer: the reference of the tests.
DenseSolution referenceSolution(const OcpQp& qp);

}  // namespace codrive::solver::test
