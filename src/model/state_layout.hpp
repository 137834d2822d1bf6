#pragma once
// Named indices of the planning model's reduced state x = [n, mu, vx, vy, r, F_M, delta] and
// input u = [dF_M, ddelta, M_tv] (the paper's lifted formulation: F_M and delta are states, their
// rates are inputs; M_tv is not lifted so it can act in highly transient situations).
#include <Eigen/Core>

namespace codrive::model {

namespace X {
enum : int { kN = 0, kMu, kVx, kVy, kR, kFm, kDelta, kSize };
}
namespace U {
enum : int { kDFm = 0, kDDelta, kMtv, kSize };
}
constexpr int kNx = X::kSize;
constexpr int kNu = U::kSize;
constexpr int kNz = kNx + kNu;  ///< stage variables z = [x; u]

template <class T>
using StateT = Eigen::Matrix<T, kNx, 1>;
template <class T>
using InputT = Eigen::Matrix<T, kNu, 1>;
using State = StateT<double>;
using Input = InputT<double>;

inline const char* stateName(int i) {
  static const char* names[] = {"n_m", "mu_rad", "vx_mps", "vy_mps", "r_radps", "fm_n", "delta_rad"};
  return names[i];
}
inline const char* inputName(int i) {
  static const char* names[] = {"dfm_nps", "ddelta_radps", "mtv_nm"};
  return names[i];
}

}  // namespace codrive::model
