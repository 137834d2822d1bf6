// Iterative refinement of the interior-point Newton step on the unreduced KKT system.
//
// The step (dw, dpi, dt, dlam, ds, dlam_s) meets the slack and complementarity rows by
// construction; what rounding leaves is the residual of the stationarity rows,
//   r_w = H dw + E^T dpi - G^T sigma dlam + r_stat,   r_s = zq ds - dlam - dlam_s + rs,
// and of the dynamics. These involve only data-sized numbers, so they are computed accurately
// even when lam / t is huge; the correction solves the same condensed system with r_w, r_s as
// residuals and zero slack / complementarity residuals.
#include <algorithm>
#include <cmath>

#include "solver/qp/riccati_qp_solver.hpp"
#include "solver/qp/small_dense_kernels.hpp"

namespace codrive::solver {

double RiccatiQpSolver::linearizedResidual(const OcpQp& qp) {
  const int N = dims_.N;
  const bool fixed = dims_.fixed_initial_state;
  double norm = 0.0;
  for (int k = 0; k <= N; ++k) {
    StageRows& w = rows_[k];
    const int nu = dims_.nu[k], nx = dims_.nx[k];
    w.lam_row.setZero();  // scratch: the multiplier step per row
    for (int i = 0; i < w.n_sides; ++i) w.lam_row[w.row[i]] += w.sign[i] * w.dlam[i];
    for (int i = w.n_hard; i < w.n_sides; ++i) {
      w.rsl[i] = w.rs[i] + w.zq[i] * w.ds[i] - w.dlam[i] - w.dlams[i];
      norm = std::max(norm, std::abs(w.rsl[i]));
    }
    using namespace kernels;
    const double* dlam_g = w.lam_row.data() + nu + nx;
    Eigen::VectorXd& ru = lin_res_u_[k];
    Eigen::VectorXd& rx = lin_res_x_[k];
    ru = rstat_u_[k] - w.lam_row.head(nu);
    gemv(qp.R[k], du_[k].data(), ru.data());
    gemv(qp.S[k], dx_[k].data(), ru.data());
    if (w.has_d) gemvT(qp.D[k], dlam_g, ru.data(), -1.0);
    if (k < N) gemvT(qp.B[k], dpi_[k].data(), ru.data());
    norm = std::max(norm, ru.lpNorm<Eigen::Infinity>());
    if (k == 0 && fixed) {
      rx.setZero();
    } else {
      rx = rstat_x_[k] - w.lam_row.segment(nu, nx);
      gemv(qp.Q[k], dx_[k].data(), rx.data());
      gemvT(qp.S[k], du_[k].data(), rx.data());
      gemvT(qp.C[k], dlam_g, rx.data(), -1.0);
      if (k < N) gemvT(qp.A[k], dpi_[k].data(), rx.data());
      if (k > 0) rx -= dpi_[k - 1];
      norm = std::max(norm, rx.lpNorm<Eigen::Infinity>());
    }
    if (k < N) {
      Eigen::VectorXd& rd = lin_res_d_[k];
      rd = rdyn_[k] - dx_[k + 1];
      kernels::gemv(qp.A[k], dx_[k].data(), rd.data());
      kernels::gemv(qp.B[k], du_[k].data(), rd.data());
      norm = std::max(norm, rd.lpNorm<Eigen::Infinity>());
    }
  }
  return norm;
}

void RiccatiQpSolver::refineStep(const OcpQp& qp) {
  const int N = dims_.N;
  // Condensed right-hand side: only soft sides carry a residual (rho = 0, rho_s = -r_s).
  for (int k = 0; k <= N; ++k) {
    StageRows& w = rows_[k];
    const int nu = dims_.nu[k], nx = dims_.nx[k];
    w.rho.setZero();
    for (int i = w.n_hard; i < w.n_sides; ++i)
      w.rho[w.row[i]] += w.sign[i] * w.a[i] * w.rsl[i] * w.invds[i];
    rt_[k] = lin_res_u_[k] - w.rho.head(nu);
    if (w.has_d) kernels::gemvT(qp.D[k], w.rho.data() + nu + nx, rt_[k].data(), -1.0);
    qt_[k] = lin_res_x_[k] - w.rho.segment(nu, nx);
    kernels::gemvT(qp.C[k], w.rho.data() + nu + nx, qt_[k].data(), -1.0);
    if (k < N) bt_[k] = lin_res_d_[k];
  }
  riccati_.solve(qp.A, qp.B, qt_, rt_, bt_, cx_, cu_, cpi_);
  for (int k = 0; k <= N; ++k) {
    dx_[k] += cx_[k];
    du_[k] += cu_[k];
    if (k < N) dpi_[k] += cpi_[k];
    StageRows& w = rows_[k];
    evalRows(qp, k, cx_[k], cu_[k], w.dgc);  // G times the correction
    w.dg += w.dgc;
    for (int i = 0; i < w.n_hard; ++i) {
      const double ct = w.sign[i] * w.dgc[w.row[i]];
      w.dt[i] += ct;
      w.dlam[i] -= w.lam[i] * ct * w.inv_t[i];
    }
    for (int i = w.n_hard; i < w.n_sides; ++i) {
      const double sg = w.sign[i] * w.dgc[w.row[i]];
      const double cs = (-w.rsl[i] - w.a[i] * sg) * w.invds[i];
      const double ct = sg + cs;
      w.dt[i] += ct;
      w.dlam[i] -= w.lam[i] * ct * w.inv_t[i];
      w.ds[i] += cs;
      w.dlams[i] -= w.lams[i] * cs * w.inv_s[i];
    }
  }
}

}  // namespace codrive::solver
