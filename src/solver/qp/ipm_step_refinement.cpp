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
    for (int j = 0; j < w.m; ++j) {
      double dl = 0.0;
      if (w.on_lo[j]) {
        dl += w.dlam_lo[j];
        if (w.soft_lo[j]) {
          w.rsl_lo[j] = w.rs_lo[j] + w.zq_lo[j] * w.ds_lo[j] - w.dlam_lo[j] - w.dlams_lo[j];
          norm = std::max(norm, std::abs(w.rsl_lo[j]));
        }
      }
      if (w.on_up[j]) {
        dl -= w.dlam_up[j];
        if (w.soft_up[j]) {
          w.rsl_up[j] = w.rs_up[j] + w.zq_up[j] * w.ds_up[j] - w.dlam_up[j] - w.dlams_up[j];
          norm = std::max(norm, std::abs(w.rsl_up[j]));
        }
      }
      w.lam_row[j] = dl;  // scratch: the multiplier step per row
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
    for (int j = 0; j < w.m; ++j) {
      double rj = 0.0;
      if (w.soft_lo[j]) rj += (w.lam_lo[j] / w.t_lo[j]) * w.rsl_lo[j] * w.invds_lo[j];
      if (w.soft_up[j]) rj -= (w.lam_up[j] / w.t_up[j]) * w.rsl_up[j] * w.invds_up[j];
      w.rho[j] = rj;
    }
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
    evalRows(qp, k, cx_[k], cu_[k], w.dg);  // G times the correction
    const auto correct = [](bool soft, double sg, double t, double lam, double sl, double lams,
                            double invds, double rsl, double& dt, double& dlam, double& ds,
                            double& dlams) {
      const double cs = soft ? (-rsl - (lam / t) * sg) * invds : 0.0;
      const double ct = sg + cs;
      dt += ct;
      dlam -= lam * ct / t;
      if (soft) {
        ds += cs;
        dlams -= lams * cs / sl;
      }
    };
    for (int j = 0; j < w.m; ++j) {
      if (w.on_lo[j])
        correct(w.soft_lo[j], w.dg[j], w.t_lo[j], w.lam_lo[j], w.s_lo[j], w.lams_lo[j],
                w.invds_lo[j], w.rsl_lo[j], w.dt_lo[j], w.dlam_lo[j], w.ds_lo[j], w.dlams_lo[j]);
      if (w.on_up[j])
        correct(w.soft_up[j], -w.dg[j], w.t_up[j], w.lam_up[j], w.s_up[j], w.lams_up[j],
                w.invds_up[j], w.rsl_up[j], w.dt_up[j], w.dlam_up[j], w.ds_up[j], w.dlams_up[j]);
    }
  }
}

}  // namespace codrive::solver
