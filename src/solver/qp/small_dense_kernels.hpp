#pragma once
// Products of the small dense blocks of an OCP-QP stage (sizes ~3-15), written as plain loops
// over contiguous columns. At these sizes Eigen's general products spend most of their time in
// blocking, packing and dispatch; these loops let the compiler vectorise the column sweeps and
// never allocate. Matrices are Eigen's column-major MatrixXd; vectors are raw pointers so that
// segments of longer vectors can be passed.
#include <type_traits>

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

/// Compile-time sizes of one stage (Eigen::Dynamic: known at run time only). The stage loops of
/// the interior-point solver are written once on these; a stage of the sizes the MPC solves gets
/// Eigen's unrolled fixed-size products, any other the loops above.
template <int NX, int NU, int NG>
struct StageSizes {
  static constexpr int nx = NX, nu = NU, ng = NG;
  static constexpr bool fixed = NX != Eigen::Dynamic && NU != Eigen::Dynamic && NG != Eigen::Dynamic;
};
using DynamicStage = StageSizes<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>;

/// Segment [offset, offset + n) of a vector, of compile-time size N (or Dynamic); const in, const out.
template <int N, class V>
inline auto segmentN(V& v, Eigen::Index offset, Eigen::Index n) {
  using M = Eigen::Matrix<double, N, 1>;
  using Mapped = std::conditional_t<std::is_const_v<V>, const M, M>;
  return Eigen::Map<Mapped>(v.data() + offset, n);
}

/// y += alpha A x with A of R x C (compile-time sizes, or Dynamic).
template <int R, int C>
inline void gemvN(const Eigen::MatrixXd& A, const double* x, double* y, double alpha = 1.0) {
  if constexpr (R == Eigen::Dynamic || C == Eigen::Dynamic) {
    gemv(A, x, y, alpha);
  } else {
    Eigen::Map<Eigen::Matrix<double, R, 1>>(y).noalias() +=
        alpha * Eigen::Map<const Eigen::Matrix<double, R, C>>(A.data()).lazyProduct(Eigen::Map<const Eigen::Matrix<double, C, 1>>(x));
  }
}

/// y += alpha A^T x with A of R x C.
template <int R, int C>
inline void gemvTN(const Eigen::MatrixXd& A, const double* x, double* y, double alpha = 1.0) {
  if constexpr (R == Eigen::Dynamic || C == Eigen::Dynamic) {
    gemvT(A, x, y, alpha);
  } else {
    Eigen::Map<Eigen::Matrix<double, C, 1>>(y).noalias() +=
        alpha * Eigen::Map<const Eigen::Matrix<double, R, C>>(A.data()).transpose().lazyProduct(
                    Eigen::Map<const Eigen::Matrix<double, R, 1>>(x));
  }
}

/// C += A^T diag(w) B with A of R x CA, B of R x CB; symmetric: A = B, only then the result is
/// mirrored to be exactly symmetric. WB (R x CB) is scratch for diag(w) B.
template <int R, int CA, int CB>
inline void weightedTN(const Eigen::MatrixXd& A, const double* w, const Eigen::MatrixXd& B, Eigen::MatrixXd& WB,
                       Eigen::MatrixXd& C, bool symmetric) {
  if constexpr (R == Eigen::Dynamic || CA == Eigen::Dynamic || CB == Eigen::Dynamic) {
    const Eigen::Index r = B.rows();
    for (Eigen::Index j = 0; j < B.cols(); ++j)
      for (Eigen::Index i = 0; i < r; ++i) WB(i, j) = w[i] * B(i, j);
    if (symmetric) symTN(A, WB, C);
    else gemmTN(A, WB, C);
  } else {
    const Eigen::Map<const Eigen::Matrix<double, R, CA>> a(A.data());
    const Eigen::Map<const Eigen::Matrix<double, R, CB>> b(B.data());
    const Eigen::Matrix<double, R, CB> wb = Eigen::Map<const Eigen::Matrix<double, R, 1>>(w).asDiagonal() * b;
    Eigen::Map<Eigen::Matrix<double, CA, CB>> c(C.data());
    if (symmetric) {  // A = B: the lower triangle, mirrored
      for (int j = 0; j < CB; ++j)
        for (int i = j; i < CA; ++i) c(i, j) = c(j, i) = c(i, j) + a.col(i).dot(wb.col(j));
    } else {
      c.noalias() += a.transpose().lazyProduct(wb);
    }
  }
}

}  // namespace codrive::solver::kernels
