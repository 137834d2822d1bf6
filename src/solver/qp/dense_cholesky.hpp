#pragma once
// In-place Cholesky of a small dense SPD block, without allocation, reporting failure instead of
// producing NaN (the Riccati recursion regularises and retries on failure).
#include <cmath>

#include <Eigen/Dense>

namespace codrive::solver {

/// Overwrites the lower triangle of `m` with L, m = L L^T. Returns false when a pivot is not
/// positive or not finite (the strict upper triangle is left untouched).
inline bool choleskyInPlace(Eigen::MatrixXd& m) {
  const Eigen::Index n = m.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = m(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= m(j, k) * m(j, k);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double ljj = std::sqrt(d);
    m(j, j) = ljj;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = m(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= m(i, k) * m(j, k);
      m(i, j) = s / ljj;
    }
  }
  return true;
}

}  // namespace codrive::solver
