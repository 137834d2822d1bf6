// Residuals of the KKT conditions at the interior-point iterate, and the infeasibility test.
#include <algorithm>
#include <cmath>

#include "solver/qp/riccati_qp_solver.hpp"
#include "solver/qp/small_dense_kernels.hpp"

namespace codrive::solver {

void RiccatiQpSolver::sideResiduals(int k, ResidualNorms& n) {
  StageRows& w = rows_[k];
  // w.g, the rows at the iterate, is set by initialize() and kept up to date by takeStep().
  // Side i: t = sign (g - d) + s >= 0, and for soft sides z + zq s - lam - lam_s = 0.
  w.lam_row.setZero();
  for (int i = 0; i < w.n_sides; ++i) {
    const double lam = w.lam[i], t = w.t[i];
    w.rt[i] = w.sign[i] * (w.g[w.row[i]] - w.d[i]) + w.s[i] - t;  // s = 0 on hard sides
    n.ineq = std::max(n.ineq, std::abs(w.rt[i]));
    n.comp = std::max(n.comp, lam * t);
    n.mu_sum += lam * t;
    n.mults = std::max(n.mults, lam);
    n.gap += lam * w.sign[i] * w.d[i];
    w.lam_row[w.row[i]] += w.sign[i] * lam;
  }
  for (int i = w.n_hard; i < w.n_sides; ++i) {
    const double sl = w.s[i], lams = w.lams[i];
    w.rs[i] = w.z[i] + w.zq[i] * sl - w.lam[i] - lams;
    n.stat = std::max(n.stat, std::abs(w.rs[i]));
    n.comp = std::max(n.comp, lams * sl);
    n.mu_sum += lams * sl;
    n.ray = std::max(n.ray, w.lam[i] + lams);
  }
}

template <class Z>
void RiccatiQpSolver::stationarityResiduals(const OcpQp& qp, int k, ResidualNorms& n) {
  using namespace kernels;
  constexpr int NX = Z::nx, NU = Z::nu, NG = Z::ng;
  StageRows& w = rows_[k];
  const int nu = dims_.nu[k], nx = dims_.nx[k], ng = dims_.ng[k];
  const bool x_fixed = (k == 0 && dims_.fixed_initial_state);
  // Multiplier part of the stationarity: E^T pi - G^T lam (alone it is the Farkas ray).
  const auto lam_g = segmentN<NG>(w.lam_row, nu + nx, ng);
  auto ray_u = segmentN<NU>(ray_u_[k], 0, nu);
  auto ray_x = segmentN<NX>(ray_x_[k], 0, nx);
  auto rstat_u = segmentN<NU>(rstat_u_[k], 0, nu);
  auto rstat_x = segmentN<NX>(rstat_x_[k], 0, nx);
  ray_u = -segmentN<NU>(w.lam_row, 0, nu);
  ray_x = -segmentN<NX>(w.lam_row, nu, nx);
  if (w.has_d) gemvTN<NG, NU>(qp.D[k], lam_g.data(), ray_u.data(), -1.0);
  gemvTN<NG, NX>(qp.C[k], lam_g.data(), ray_x.data(), -1.0);
  if (k < dims_.N) {
    gemvTN<NX, NU>(qp.B[k], pi_[k].data(), ray_u.data());
    gemvTN<NX, NX>(qp.A[k], pi_[k].data(), ray_x.data());
  }
  if (k > 0) ray_x -= segmentN<NX>(pi_[k - 1], 0, nx);
  rstat_u = ray_u + segmentN<NU>(qp.r[k], 0, nu);
  gemvN<NU, NU>(qp.R[k], u_[k].data(), rstat_u.data());
  gemvN<NU, NX>(qp.S[k], x_[k].data(), rstat_u.data());
  if (nu > 0) {
    n.stat = std::max(n.stat, rstat_u.cwiseAbs().maxCoeff());
    n.ray = std::max(n.ray, ray_u.cwiseAbs().maxCoeff());
  }
  if (!x_fixed) {
    rstat_x = ray_x + segmentN<NX>(qp.q[k], 0, nx);
    gemvN<NX, NX>(qp.Q[k], x_[k].data(), rstat_x.data());
    gemvTN<NU, NX>(qp.S[k], u_[k].data(), rstat_x.data());
    if (nx > 0) {
      n.stat = std::max(n.stat, rstat_x.cwiseAbs().maxCoeff());
      n.ray = std::max(n.ray, ray_x.cwiseAbs().maxCoeff());
    }
  } else if (ng > 0) {
    // Constant part of the rows at the given x_0 (dg is scratch until the step is computed).
    auto cx = segmentN<NG>(w.dg, nu + nx, ng);
    cx.setZero();
    gemvN<NG, NX>(qp.C[k], x_[k].data(), cx.data());
    n.gap -= lam_g.dot(cx);
  }
}

template <class Z>
void RiccatiQpSolver::dynamicsResiduals(const OcpQp& qp, int k, ResidualNorms& n) {
  using namespace kernels;
  constexpr int NX = Z::nx, NU = Z::nu;
  // sizes of the next stage (equal to this one's on a fixed-size stage)
  const int nx1 = dims_.nx[k + 1];
  auto rd = segmentN<NX>(rdyn_[k], 0, nx1);
  const auto pi = segmentN<NX>(pi_[k], 0, nx1);
  const auto b = segmentN<NX>(qp.b[k], 0, nx1);
  rd = b - segmentN<NX>(x_[k + 1], 0, nx1);
  gemvN<NX, NX>(qp.A[k], x_[k].data(), rd.data());
  gemvN<NX, NU>(qp.B[k], u_[k].data(), rd.data());
  if (nx1 > 0) {
    n.eq = std::max(n.eq, rd.cwiseAbs().maxCoeff());
    n.mults = std::max(n.mults, pi.cwiseAbs().maxCoeff());
  }
  n.gap += pi.dot(b);
  if (k == 0 && dims_.fixed_initial_state) {  // constant A_0 x_0 of the first dynamics (bt is scratch here)
    auto ax = segmentN<NX>(bt_[k], 0, nx1);
    ax.setZero();
    gemvN<NX, NX>(qp.A[k], x_[k].data(), ax.data());
    n.gap += pi.dot(ax);
  }
}

bool RiccatiQpSolver::computeResiduals(const OcpQp& qp) {
  const int N = dims_.N;
  ResidualNorms n;
  for (int k = 0; k <= N; ++k) {
    sideResiduals(k, n);
    forStage(k, [&](auto z) {
      using Z = decltype(z);
      stationarityResiduals<Z>(qp, k, n);
      if (k < N) dynamicsResiduals<Z>(qp, k, n);
    });
  }
  stats_.residuals = QpResiduals{n.stat, n.eq, n.ineq, n.comp};
  mu_ = pairs_ > 0 ? n.mu_sum / pairs_ : 0.0;
  ray_residual_ = n.ray;
  ray_gap_ = n.gap;
  multiplier_norm_ = n.mults;
  return std::isfinite(n.stat) && std::isfinite(n.eq) && std::isfinite(n.ineq) && std::isfinite(n.comp) &&
         std::isfinite(n.gap);
}

bool RiccatiQpSolver::updateResiduals(double alpha) {
  // Stationarity, dynamics and inequality residuals are linear in the iterate, and the Newton
  // step zeroes their linearisation: a step alpha leaves (1 - alpha) of each, up to the linear
  // solve's error (regularisation, rounding), which the computed residuals at convergence bound.
  // Complementarity is not linear: it is taken at the new iterate.
  // The infeasibility test needs the multipliers' own part of the stationarity (the Farkas ray):
  // once the multipliers are large enough for it to apply, the residuals are computed.
  if (multiplier_norm_ >= settings_.min_infeasibility_multiplier) return false;
  const double f = 1.0 - alpha;
  double comp = 0.0, mu_sum = 0.0, mults = 0.0;
  for (int k = 0; k <= dims_.N; ++k) {
    StageRows& w = rows_[k];
    for (int i = 0; i < w.n_sides; ++i) {
      const double lt = w.lam[i] * w.t[i];
      w.rt[i] *= f;
      comp = std::max(comp, lt);
      mu_sum += lt;
      mults = std::max(mults, w.lam[i]);
    }
    for (int i = w.n_hard; i < w.n_sides; ++i) {
      const double ls = w.lams[i] * w.s[i];
      w.rs[i] *= f;
      comp = std::max(comp, ls);
      mu_sum += ls;
    }
    rstat_u_[k] *= f;
    rstat_x_[k] *= f;
    if (k < dims_.N) {
      rdyn_[k] *= f;
      if (pi_[k].size() > 0) mults = std::max(mults, pi_[k].cwiseAbs().maxCoeff());
    }
  }
  if (!std::isfinite(comp) || !(mults < settings_.min_infeasibility_multiplier)) return false;
  QpResiduals& r = stats_.residuals;
  r = QpResiduals{f * r.stationarity, f * r.equality, f * r.inequality, comp};
  mu_ = pairs_ > 0 ? mu_sum / pairs_ : 0.0;
  multiplier_norm_ = mults;
  return true;
}

bool RiccatiQpSolver::infeasibilityCertified() const {
  // Normalised by the multipliers' size, (pi, lam) must nearly satisfy E^T pi = G^T lam,
  // lam >= 0 with a positive gap g^T lam - e^T pi: then no primal point is feasible.
  const double n = multiplier_norm_;
  if (n < settings_.min_infeasibility_multiplier) return false;
  const double tol = settings_.tol_infeasibility;
  return ray_residual_ <= tol * scale_stat_ * n && ray_gap_ >= std::sqrt(tol) * scale_ineq_ * n;
}

}  // namespace codrive::solver
