#pragma once
// Riccati recursion for the Newton step of an OCP-QP: solves the equality-constrained LQ problem
//
//   min  sum_k 1/2 [x;u]^T [Q_k S_k^T; S_k R_k] [x;u] + q_k^T x + r_k^T u
//   s.t. x_{k+1} = A_k x_k + B_k u_k + b_k,     x_0 = 0 if the initial state is fixed
//
// in O(N (nx + nu)^3): a backward sweep factorises R_k + B_k^T P_{k+1} B_k (Cholesky) and builds
// the cost-to-go Hessians P_k, which depend on the Hessians only, so one factorisation serves
// several right-hand sides (predictor and corrector); solve() sweeps the gradients backward and
// the trajectory forward. Workspaces are sized at construction; neither call allocates.
#include <vector>

#include <Eigen/Dense>

#include "solver/qp/ocp_qp.hpp"

namespace codrive::solver {

class RiccatiRecursion {
 public:
  explicit RiccatiRecursion(const OcpQpDims& dims);

  /// Factorises with the dynamics A, B and per-stage Hessian blocks Q, R, S. `regularization` is
  /// added to every pivot block; a block that is not positive definite is retried with 100x
  /// more, up to `max_regularization`. Returns false when that is not enough.
  bool factorize(const std::vector<Eigen::MatrixXd>& A, const std::vector<Eigen::MatrixXd>& B,
                 const std::vector<Eigen::MatrixXd>& Q, const std::vector<Eigen::MatrixXd>& R,
                 const std::vector<Eigen::MatrixXd>& S, double regularization,
                 double max_regularization);

  /// Solves with gradients q, r and offsets b after factorize(); writes the trajectory dx, du and
  /// the dynamics multipliers dpi (dpi_k = P_{k+1} dx_{k+1} + p_{k+1}).
  void solve(const std::vector<Eigen::MatrixXd>& A, const std::vector<Eigen::MatrixXd>& B,
             const std::vector<Eigen::VectorXd>& q, const std::vector<Eigen::VectorXd>& r,
             const std::vector<Eigen::VectorXd>& b, std::vector<Eigen::VectorXd>& dx,
             std::vector<Eigen::VectorXd>& du, std::vector<Eigen::VectorXd>& dpi);

  /// Largest regularisation the last factorize() needed.
  double usedRegularization() const { return used_regularization_; }

 private:
  bool factorPivot(const Eigen::MatrixXd& block, Eigen::MatrixXd& chol, double regularization,
                   double max_regularization);
  template <int NX, int NU>
  bool factorizeFixedSize(const std::vector<Eigen::MatrixXd>& A, const std::vector<Eigen::MatrixXd>& B,
                          const std::vector<Eigen::MatrixXd>& Q, const std::vector<Eigen::MatrixXd>& R,
                          const std::vector<Eigen::MatrixXd>& S, double regularization, double max_regularization);

  OcpQpDims dims_;
  std::vector<Eigen::MatrixXd> P_;      ///< cost-to-go Hessian of stage k
  std::vector<Eigen::MatrixXd> L_;      ///< Cholesky factor of R_k + B_k^T P_{k+1} B_k
  std::vector<Eigen::MatrixXd> Lt_;     ///< L_k^{-1} (S_k + B_k^T P_{k+1} A_k)
  std::vector<Eigen::MatrixXd> PA_, PB_, Re_;  ///< per-stage scratch
  std::vector<Eigen::VectorXd> p_, l_, v_, w_;
  Eigen::MatrixXd P0_chol_;             ///< Cholesky of P_0 when x_0 is free
  double used_regularization_ = 0.0;
  /// Every stage has 7 states and 3 inputs (MPC-Curv's real-time QP) and x_0 is fixed: the
  /// compile-time-size recursion of riccati_fixed_size.hpp serves.
  bool fixed_7x3_ = false;
};

}  // namespace codrive::solver
