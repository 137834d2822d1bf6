#pragma once
// Stage cost shared by TRO (6) and MPC-Curv (7):
//   J = -s_dot + u^T R u + q_beta (beta_dyn - beta_kin)^2 [+ q_n (n - n_ref)^2 for MPC-Curv]
#include "model/bicycle_model.hpp"

namespace codrive::model {

struct CostWeights {
  double r_dfm = 1e-9;      ///< weight on dF_M^2 [(N/s)^-2]
  double r_ddelta = 0.05;   ///< weight on ddelta^2 [(rad/s)^-2]
  double r_mtv = 1e-8;      ///< weight on M_tv^2 [(N m)^-2]
  double q_beta = 1.0;      ///< side-slip regulariser [rad^-2]
  double q_n = 0.0;         ///< path-following weight on n^2 [m^-2] (MPC only)
};

/// n_ref_m: the offset the path cost pulls towards (MPC-Curv: the TRO line's n at this s).
template <class T>
T stageCost(const VehicleParams& p, const CostWeights& w, const StateT<T>& x, const InputT<T>& u, double kappa,
            double n_ref_m = 0.0) {
  const T beta = sideSlipDifference(p, x);
  const T dn = x(X::kN) - n_ref_m;
  return -progressRate(x, kappa) + w.r_dfm * u(U::kDFm) * u(U::kDFm) + w.r_ddelta * u(U::kDDelta) * u(U::kDDelta) +
         w.r_mtv * u(U::kMtv) * u(U::kMtv) + w.q_beta * beta * beta + w.q_n * dn * dn;
}

}  // namespace codrive::model
