#pragma once
// Small helpers shared by the QP solver tests.
#include <algorithm>
#include <vector>

#include <Eigen/Dense>

namespace codrive::solver::test {

/// max_k |a_k - b_k|_inf
inline double maxDifference(const std::vector<Eigen::VectorXd>& a,
                            const std::vector<Eigen::VectorXd>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, (a[k] - b[k]).lpNorm<Eigen::Infinity>());
  return d;
}

inline double maxNorm(const std::vector<Eigen::VectorXd>& a) {
  double d = 0.0;
  for (const auto& v : a) d = std::max(d, v.lpNorm<Eigen::Infinity>());
  return d;
}

inline bool allFinite(const std::vector<Eigen::VectorXd>& a) {
  return std::all_of(a.begin(), a.end(), [](const Eigen::VectorXd& v) { return v.allFinite(); });
}

}  // namespace codrive::solver::test
