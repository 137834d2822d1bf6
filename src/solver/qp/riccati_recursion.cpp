#include "solver/qp/riccati_recursion.hpp"

#include <algorithm>

#include "solver/qp/dense_cholesky.hpp"
#include "solver/qp/riccati_fixed_size.hpp"
#include "solver/qp/small_dense_kernels.hpp"

namespace codrive::solver {
namespace {

// P = (P + P^T) / 2 in place: the recursion below reads only the lower triangle.
void symmetrize(Eigen::MatrixXd& P) {
  for (Eigen::Index j = 0; j < P.cols(); ++j)
    for (Eigen::Index i = j + 1; i < P.rows(); ++i) P(i, j) = P(j, i) = 0.5 * (P(i, j) + P(j, i));
}

}  // namespace

RiccatiRecursion::RiccatiRecursion(const OcpQpDims& dims) : dims_(dims) {
  dims_.check();
  const int N = dims_.N;
  for (int k = 0; k <= N; ++k) {
    const int nx = dims_.nx[k], nu = dims_.nu[k];
    const int nx1 = k < N ? dims_.nx[k + 1] : 0;
    P_.emplace_back(nx, nx);
    L_.emplace_back(nu, nu);
    Lt_.emplace_back(nu, nx);
    PA_.emplace_back(nx1, nx);
    PB_.emplace_back(nx1, nu);
    Re_.emplace_back(nu, nu);
    p_.emplace_back(nx);
    l_.emplace_back(nu);
    v_.emplace_back(nx1);
    w_.emplace_back(nu);
  }
  P0_chol_.resize(dims_.nx[0], dims_.nx[0]);
  fixed_7x3_ = dims_.fixed_initial_state && dims_.nx[N] == 7 && dims_.nu[N] == 0;
  for (int k = 0; k < N; ++k) fixed_7x3_ = fixed_7x3_ && dims_.nx[k] == 7 && dims_.nu[k] == 3;
}

template <int NX, int NU>
bool RiccatiRecursion::factorizeFixedSize(const std::vector<Eigen::MatrixXd>& A, const std::vector<Eigen::MatrixXd>& B,
                                          const std::vector<Eigen::MatrixXd>& Q, const std::vector<Eigen::MatrixXd>& R,
                                          const std::vector<Eigen::MatrixXd>& S, double regularization,
                                          double max_regularization) {
  const int N = dims_.N;
  P_[N] = Q[N];
  symmetrize(P_[N]);
  for (int k = N - 1; k >= 0; --k) {
    riccati_fixed::condenseStage<NX, NU>(A[k], B[k], Q[k], R[k], S[k], P_[k + 1], Re_[k], Lt_[k], P_[k]);
    if (!factorPivot(Re_[k], L_[k], regularization, max_regularization)) return false;
    riccati_fixed::finishStage<NX, NU>(L_[k], Lt_[k], k == 0 ? nullptr : &P_[k]);  // P_0 is not needed
  }
  return true;
}

bool RiccatiRecursion::factorPivot(const Eigen::MatrixXd& block, Eigen::MatrixXd& chol,
                                   double regularization, double max_regularization) {
  for (double reg = regularization;; reg = std::max(100.0 * reg, 1e-14)) {
    chol = block;
    chol.diagonal().array() += reg;
    if (choleskyInPlace(chol)) {
      used_regularization_ = std::max(used_regularization_, reg);
      return true;
    }
    if (reg >= max_regularization) return false;
  }
}

bool RiccatiRecursion::factorize(const std::vector<Eigen::MatrixXd>& A,
                                 const std::vector<Eigen::MatrixXd>& B,
                                 const std::vector<Eigen::MatrixXd>& Q,
                                 const std::vector<Eigen::MatrixXd>& R,
                                 const std::vector<Eigen::MatrixXd>& S, double regularization,
                                 double max_regularization) {
  using namespace kernels;
  used_regularization_ = 0.0;
  if (fixed_7x3_) return factorizeFixedSize<7, 3>(A, B, Q, R, S, regularization, max_regularization);
  const int N = dims_.N;
  for (int k = N; k >= 0; --k) {
    // Condense stage k onto the cost-to-go of stage k + 1. Symmetric products fill the lower
    // triangle and mirror it, so every P_k is exactly symmetric.
    Eigen::MatrixXd& Re = Re_[k];
    Eigen::MatrixXd& Lt = Lt_[k];
    Eigen::MatrixXd& P = P_[k];
    Re = R[k];
    Lt = S[k];
    P = Q[k];
    symmetrize(P);
    if (k < N) {
      gemm(P_[k + 1], A[k], PA_[k]);
      gemm(P_[k + 1], B[k], PB_[k]);
      symTN(B[k], PB_[k], Re);
      gemmTN(B[k], PA_[k], Lt);
      symTN(A[k], PA_[k], P);
    }
    if (dims_.nu[k] > 0) {
      if (!factorPivot(Re, L_[k], regularization, max_regularization)) return false;
      for (Eigen::Index j = 0; j < Lt.cols(); ++j) lowerSolve(L_[k], Lt.data() + j * Lt.rows());
      if (k == 0 && dims_.fixed_initial_state) break;  // P_0 is not needed
      symTN(Lt, Lt, P, -1.0);
    }
  }
  if (!dims_.fixed_initial_state)
    return factorPivot(P_[0], P0_chol_, regularization, max_regularization);
  return true;
}

void RiccatiRecursion::solve(const std::vector<Eigen::MatrixXd>& A,
                             const std::vector<Eigen::MatrixXd>& B,
                             const std::vector<Eigen::VectorXd>& q,
                             const std::vector<Eigen::VectorXd>& r,
                             const std::vector<Eigen::VectorXd>& b, std::vector<Eigen::VectorXd>& dx,
                             std::vector<Eigen::VectorXd>& du, std::vector<Eigen::VectorXd>& dpi) {
  using namespace kernels;
  const int N = dims_.N;
  if (fixed_7x3_) {
    riccati_fixed::solve<7, 3>(N, A, B, q, r, b, P_, L_, Lt_, p_, l_, dx, du, dpi);
    return;
  }
  const bool fixed = dims_.fixed_initial_state;
  // Backward: linear part of the cost-to-go, p_k = qe - Lt^T L^{-1} re.
  for (int k = N; k >= 0; --k) {
    Eigen::VectorXd& l = l_[k];
    Eigen::VectorXd& p = p_[k];
    l = r[k];
    p = q[k];
    if (k < N) {
      Eigen::VectorXd& v = v_[k];
      v = p_[k + 1];
      gemv(P_[k + 1], b[k].data(), v.data());
      gemvT(B[k], v.data(), l.data());
      gemvT(A[k], v.data(), p.data());
    }
    if (dims_.nu[k] > 0) {
      lowerSolve(L_[k], l.data());
      if (k == 0 && fixed) break;
      gemvT(Lt_[k], l.data(), p.data(), -1.0);
    }
  }
  // Forward: x_0, then u_k = -L^{-T} (Lt x_k + l), x_{k+1} = A x + B u + b.
  if (fixed) {
    dx[0].setZero();
  } else {
    dx[0] = -p_[0];
    lowerSolve(P0_chol_, dx[0].data());
    lowerTransposeSolve(P0_chol_, dx[0].data());
  }
  for (int k = 0; k <= N; ++k) {
    if (dims_.nu[k] > 0) {
      Eigen::VectorXd& w = w_[k];
      w = l_[k];
      if (!(k == 0 && fixed)) gemv(Lt_[k], dx[k].data(), w.data());
      lowerTransposeSolve(L_[k], w.data());
      du[k] = -w;
    }
    if (k < N) {
      dx[k + 1] = b[k];
      gemv(A[k], dx[k].data(), dx[k + 1].data());
      gemv(B[k], du[k].data(), dx[k + 1].data());
      dpi[k] = p_[k + 1];
      gemv(P_[k + 1], dx[k + 1].data(), dpi[k].data());
    }
  }
}

}  // namespace codrive::solver
