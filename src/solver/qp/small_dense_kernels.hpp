#pragma once
// Products of the small dense blocks of an OCP-QP stage (sizes ~3-15), written as plain loops
// over contiguous columns. At these sizes Eigen's general products spend most of their time in
// blocking, packing and dispatch; these loops let the compiler vectorise the column sweeps and
// never allocate. Matrices are Eigen's column-major MatrixXd; vectors are raw pointers so that
// segments of longer vectors can be passed.
#include <Eigen/Dense>

namespace codrive::solver::kernels {

inline double dot(const double* a, const double* b, Eigen::Index n) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

/// y += alpha A x
inline void gemv(const Eigen::MatrixXd& A, const double* x, double* y, double alpha = 1.0) {
  const Eigen::Index r = A.rows(), c = A.cols();
  const double* a = A.data();
  for (Eigen::Index j = 0; j < c; ++j) {
    const double xj = alpha * x[j];
    const double* col = a + j * r;
    for (Eigen::Index i = 0; i < r; ++i) y[i] += col[i] * xj;
  }
}

/// y += alpha A^T x
inline void gemvT(const Eigen::MatrixXd& A, const double* x, double* y, double alpha = 1.0) {
  const Eigen::Index r = A.rows(), c = A.cols();
  const double* a = A.data();
  for (Eigen::Index j = 0; j < c; ++j) y[j] += alpha * dot(a + j * r, x, r);
}

/// C = A B (C sized by the caller, no aliasing).
inline void gemm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& C) {
  C.setZero();
  for (Eigen::Index j = 0; j < B.cols(); ++j) gemv(A, B.data() + j * B.rows(), C.data() + j * C.rows());
}

/// C += A^T B (no aliasing).
inline void gemmTN(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& C) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index j = 0; j < C.cols(); ++j)
    for (Eigen::Index i = 0; i < C.rows(); ++i)
      C(i, j) += dot(A.data() + i * n, B.data() + j * n, n);
}

/// C += sign A^T B for a symmetric result (A^T B symmetric, e.g. B = W A or B = P A): only the
/// lower triangle is computed and mirrored, so C stays exactly symmetric.
inline void symTN(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& C,
                  double sign = 1.0) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index j = 0; j < C.cols(); ++j)
    for (Eigen::Index i = j; i < C.rows(); ++i) {
      const double v = C(i, j) + sign * dot(A.data() + i * n, B.data() + j * n, n);
      C(i, j) = v;
      C(j, i) = v;
    }
}

/// x = L^{-1} x, L lower triangular (the lower triangle of `L`).
inline void lowerSolve(const Eigen::MatrixXd& L, double* x) {
  const Eigen::Index n = L.rows();
  const double* l = L.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double xj = x[j] / l[j + j * n];
    x[j] = xj;
    for (Eigen::Index i = j + 1; i < n; ++i) x[i] -= l[i + j * n] * xj;
  }
}

/// x = L^{-T} x, L lower triangular.
inline void lowerTransposeSolve(const Eigen::MatrixXd& L, double* x) {
  const Eigen::Index n = L.rows();
  const double* l = L.data();
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    const double* col = l + j * n;
    double s = x[j];
    for (Eigen::Index i = j + 1; i < n; ++i) s -= col[i] * x[i];
    x[j] = s / col[j];
  }
}

}  // namespace codrive::solver::kernels
