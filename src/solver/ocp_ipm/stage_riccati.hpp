#pragma once
// The Newton step of a stage-wise NLP as one Riccati recursion, O(N) in the stages:
//   min sum_k 1/2 dz_k^T H_k dz_k + h_k^T dz_k  (+ 1/2 dx_N^T H_N dx_N + h_N^T dx_N, non-periodic)
//   s.t. dx_{k+1} = A_k dx_k + B_k du_k + c_k,   dx_N = dx_0 when periodic.
// A periodic problem carries the closing condition's multiplier lambda through the recursion as
// a parameter: every value function is quadratic in (dx_k, lambda), and the last step solves the
// 2 nx system for (dx_0, lambda). The factorisation also reports whether the KKT matrix has the
// inertia of a minimum, which is what the interior-point method regularises against. By Sylvester's
// law the KKT matrix's negative eigenvalues are those of the reduced input Hessians plus those of
// the last system, so a minimum has none in the stages and the first state (non-periodic), or nx
// in all of them together (periodic: a stage's reduced Hessian may be indefinite with the last
// state free, and the closing condition make the lap convex). Sized at construction; factor() and solve() do not allocate.
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace codrive::solver {

class StageRiccati {
 public:
  StageRiccati(int stages, int nx, int nu, bool periodic);

  // Inputs (written by the caller before factor()/solve()).
  std::vector<Eigen::MatrixXd> H;  ///< N stage Hessians (nz x nz), symmetric
  std::vector<Eigen::VectorXd> h;  ///< N stage gradients
  std::vector<Eigen::MatrixXd> A, B;
  std::vector<Eigen::VectorXd> c;  ///< N linearisation residuals F_k(z_k) - x_{k+1}
  Eigen::MatrixXd H_terminal;      ///< non-periodic: Hessian of x_N (nx x nx)
  Eigen::VectorXd h_terminal;

  // Outputs of solve().
  std::vector<Eigen::VectorXd> dz;  ///< N stage steps [dx_k; du_k]
  Eigen::VectorXd dx_terminal;      ///< non-periodic: step of x_N
  std::vector<Eigen::VectorXd> pi;  ///< N+1 new dynamics multipliers (pi_0 = pi_N periodic, 0 else)

  /// Factorises the matrices H, A, B. Returns false when the KKT matrix does not have the
  /// inertia of a minimum (or is singular); the step is then meaningless.
  bool factor();
  /// The step for the current h, c (after a successful factor(); may be called again with new
  /// h, c, as the second-order correction does).
  void solve();
  /// solve() followed by up to `max_refinements` steps of iterative refinement on the residual
  /// of the linear system (large barrier terms near the optimum cost the recursion accuracy).
  /// Returns the residual's inf-norm relative to the right-hand side.
  double solveRefined(int max_refinements);
  /// Where the last factor() found the wrong inertia: a stage, N for the closing system, -1 none.
  int failedStage() const { return failed_stage_; }

 private:
  int N_, nx_, nu_, nl_, ny_;
  int failed_stage_ = -1;
  bool periodic_;
  std::vector<Eigen::MatrixXd> P_;   ///< N+1 value-function Hessians in (dx, lambda)
  std::vector<Eigen::VectorXd> s_;   ///< N+1 value-function gradients
  std::vector<Eigen::MatrixXd> Kx_, Kl_;
  std::vector<Eigen::VectorXd> kff_;
  std::vector<Eigen::LDLT<Eigen::MatrixXd>> ldlt_;
  Eigen::MatrixXd PB_, PA_, Qux_, Qul_, Quu_, closing_;
  Eigen::VectorXd gx_, gl_, qu_, y0_, tmp_ny_, next_;
  std::vector<Eigen::VectorXd> h_save_, c_save_, dz_save_, pi_save_;
  Eigen::VectorXd hN_save_, dxN_save_;
  /// TRO's sizes (periodic, 7 states, 3 inputs, so 7 closing multipliers), which the sweeps
  /// take with compile-time sizes; others take the dynamic ones.
  bool troSizes() const { return periodic_ && nx_ == 7 && nu_ == 3; }
  /// The stages' part of factor(), from P_N down to P_0; counts the reduced Hessians' negative
  /// eigenvalues into `negative`.
  template <int NX, int NU, int NL>
  bool backwardSweep(int& negative);
  /// solve()'s backward and forward sweeps, with compile-time sizes as backwardSweep.
  template <int NX, int NU, int NL>
  void solveSweeps();
  double residual(const std::vector<Eigen::VectorXd>& hh, const std::vector<Eigen::VectorXd>& cc, const Eigen::VectorXd& hN);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> closing_eig_;
  Eigen::LLT<Eigen::MatrixXd> first_llt_;
};

}  // namespace codrive::solver
