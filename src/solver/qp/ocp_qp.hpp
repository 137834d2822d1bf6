#pragma once
// Data of an optimal-control-structured QP (OCP-QP), stages k = 0..N:
//
//   min  sum_k 1/2 [x;u]^T [Q_k S_k^T; S_k R_k] [x;u] + q_k^T x + r_k^T u  + soft penalties
//   s.t. x_{k+1} = A_k x_k + B_k u_k + b_k                       k = 0..N-1
//        x_0 = x0                                   (when dims.fixed_initial_state)
//        lbu_k <= u_k <= ubu_k,   lbx_k <= x_k <= ubx_k,   lg_k <= C_k x_k + D_k u_k <= ug_k
//
// Bounds equal to +-inf (or beyond QpSettings::infinity) are inactive. Any side of any row can be
// soft: then it may be violated by a slack s >= 0 that costs lin * s + 1/2 quad * s^2.
//
// Row layout used for multipliers and slacks of stage k ("stage rows", m_k = nu + nx + ng):
//   [0, nu)            box on u_k
//   [nu, nu + nx)      box on x_k
//   [nu + nx, m_k)     general rows C_k x_k + D_k u_k
#include <Eigen/Dense>
#include <vector>

namespace codrive::solver {

/// Sizes of every stage, fixed at construction of data, solution and solver.
struct OcpQpDims {
  int N = 0;                       ///< number of intervals; stages are 0..N
  std::vector<int> nx, nu, ng;     ///< per stage, size N + 1 each (nu[N] is normally 0)
  bool fixed_initial_state = true; ///< x_0 = OcpQp::x0 (eliminated) instead of a free variable

  /// Same sizes on every stage; no input on the last stage.
  static OcpQpDims uniform(int N, int nx, int nu, int ng, bool fixed_initial_state = true);
  /// Rows of stage k in the layout above.
  int rows(int k) const { return nu[k] + nx[k] + ng[k]; }
  /// Throws std::invalid_argument unless sizes are consistent and non-negative.
  void check() const;
};

/// Penalties of soft rows of one constraint block; a side is soft when lin or quad is > 0.
struct SoftPenalty {
  Eigen::VectorXd lin_lower, lin_upper;   ///< linear weight on the slack [cost per unit]
  Eigen::VectorXd quad_lower, quad_upper; ///< quadratic weight on the slack
};

/// QP data, allocated once for the dimensions and refilled by the caller every tick. Defaults:
/// zero cost and dynamics, unbounded, hard.
struct OcpQp {
  explicit OcpQp(const OcpQpDims& dims);

  OcpQpDims dims;
  std::vector<Eigen::MatrixXd> A, B;  ///< k < N: nx[k+1] x nx[k], nx[k+1] x nu[k]
  std::vector<Eigen::VectorXd> b;     ///< k < N: nx[k+1]
  std::vector<Eigen::MatrixXd> Q, R, S;  ///< nx x nx, nu x nu, nu x nx
  std::vector<Eigen::VectorXd> q, r;
  std::vector<Eigen::VectorXd> lbx, ubx, lbu, ubu;
  std::vector<Eigen::MatrixXd> C, D;  ///< ng x nx, ng x nu
  std::vector<Eigen::VectorXd> lg, ug;
  std::vector<SoftPenalty> soft_x, soft_u, soft_g;  ///< all zero: hard
  Eigen::VectorXd x0;                 ///< used when dims.fixed_initial_state
};

/// Primal-dual solution; also the warm start on entry to a solve.
struct OcpQpSolution {
  explicit OcpQpSolution(const OcpQpDims& dims);

  std::vector<Eigen::VectorXd> x, u;
  std::vector<Eigen::VectorXd> pi;   ///< k < N: multiplier of x_{k+1} = A x_k + B u_k + b_k
  /// Per stage rows (layout above), >= 0: multipliers of the lower / upper sides.
  std::vector<Eigen::VectorXd> lam_lower, lam_upper;
  /// Per stage rows: slack of soft sides (0 for hard or inactive sides).
  std::vector<Eigen::VectorXd> slack_lower, slack_upper;
};

/// Objective value of a primal point, soft penalties included (constant x0 terms included).
double objective(const OcpQp& qp, const OcpQpSolution& sol);

}  // namespace codrive::solver
