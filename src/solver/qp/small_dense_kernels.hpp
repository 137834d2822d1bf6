#pragma once
// Products of the small dense blocks of an OCP-QP stage (sizes ~3-15), written as plain loops
// over contiguous columns. At these sizes Eigen's general products spend most of their time in
// blocking, packing and dispatch; these loops let the compiler vectorise the column sweeps and
// never allocate. Matrices are Eigen's column-major MatrixXd; vectors are raw pointers so that
// segments of longer vectors can be passed.
#include <Eigen/Dense>

namespace codrive::solver::kernels {

inline double dot(const double* a, const double* b, Eigen::Index n) {
  double s0 = 0.0, s1 = 0.0;  // two chains: the adds of one chain would wait on each other
  Eigen::Index i = 0;
  for (; i + 1 < n; i += 2) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
  }
  if (i < n) s0 += a[i] * b[i];
  return s0 + s1;
}

/// Dots of two vectors a0, a1 with one vector b, sharing the loads of b.
inline void dot2(const double* a0, const double* a1, const double* b, Eigen::Index n, double& d0,
                 double& d1) {
  double s0 = 0.0, s1 = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    s0 += a0[i] * b[i];
    s1 += a1[i] * b[i];
  }
  d0 = s0;
  d1 = s1;
}

/// y += alpha A x
inline void gemv(const Eigen::MatrixXd& A, const double* x, double* y, double alpha = 1.0) {
  const Eigen::Index r = A.rows(), c = A.cols();
  const double* a = A.data();
  Eigen::Index j = 0;
  for (; j + 1 < c; j += 2) {  // two columns per sweep: half the loads and stores of y
    const double x0 = alpha * x[j], x1 = alpha * x[j + 1];
    const double* c0 = a + j * r;
    const double* c1 = c0 + r;
    for (Eigen::Index i = 0; i < r; ++i) y[i] += c0[i] * x0 + c1[i] * x1;
  }
  if (j < c) {
    const double x0 = alpha * x[j];
    const double* c0 = a + j * r;
    for (Eigen::Index i = 0; i < r; ++i) y[i] += c0[i] * x0;
  }
}

/// y += alpha A^T x
inline void gemvT(const Eigen::MatrixXd& A, const double* x, double* y, double alpha = 1.0) {
  const Eigen::Index r = A.rows(), c = A.cols();
  const double* a = A.data();
  Eigen::Index j = 0;
  for (; j + 1 < c; j += 2) {
    double d0, d1;
    dot2(a + j * r, a + (j + 1) * r, x, r, d0, d1);
    y[j] += alpha * d0;
    y[j + 1] += alpha * d1;
  }
  if (j < c) y[j] += alpha * dot(a + j * r, x, r);
}

/// C = A B (C sized by the caller, no aliasing).
inline void gemm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& C) {
  C.setZero();
  for (Eigen::Index j = 0; j < B.cols(); ++j) gemv(A, B.data() + j * B.rows(), C.data() + j * C.rows());
}

/// C += A^T B (no aliasing).
inline void gemmTN(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& C) {
  for (Eigen::Index j = 0; j < C.cols(); ++j) gemvT(A, B.data() + j * B.rows(), C.data() + j * C.rows());
}

/// C += sign A^T B for a symmetric result (A^T B symmetric, e.g. B = W A or B = P A): only the
/// lower triangle is computed and mirrored, so C stays exactly symmetric.
inline void symTN(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& C,
                  double sign = 1.0) {
  const Eigen::Index n = A.rows(), m = C.rows();
  for (Eigen::Index j = 0; j < C.cols(); ++j) {
    const double* b = B.data() + j * n;
    Eigen::Index i = j;
    for (; i + 1 < m; i += 2) {
      double d0, d1;
      dot2(A.data() + i * n, A.data() + (i + 1) * n, b, n, d0, d1);
      C(i, j) = C(j, i) = C(i, j) + sign * d0;
      C(i + 1, j) = C(j, i + 1) = C(i + 1, j) + sign * d1;
    }
    if (i < m) C(i, j) = C(j, i) = C(i, j) + sign * dot(A.data() + i * n, b, n);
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
