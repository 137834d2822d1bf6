#pragma once
// Stage cost shared by TRO (6) and MPC-Curv (7):
//   J = -s_dot + u^T R u + q_beta (beta_dyn - beta_kin)^2 [+ q_n (n - n_ref)^2 for MPC-Curv]
#include <limits>

#include "model/bicycle_model.hpp"

namespace codrive::model {

/// The weights have no values of their own: config/tro.yaml (TRO) and config/mpc.yaml (MPC-Curv)
/// hold them, so a forgotten one is NaN in the cost, not another tuning.
struct CostWeights {
  double r_dfm = kUnsetWeight;     ///< weight on dF_M^2 [(N/s)^-2]
  double r_ddelta = kUnsetWeight;  ///< weight on ddelta^2 [(rad/s)^-2]
  double r_mtv = kUnsetWeight;     ///< weight on M_tv^2 [(N m)^-2]
  double q_beta = kUnsetWeight;    ///< side-slip regulariser [rad^-2]
  double q_n = kUnsetWeight;       ///< path-following weight on n^2 [m^-2] (MPC only; TRO: 0)
  static constexpr double kUnsetWeight = std::numeric_limits<double>::quiet_NaN();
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
