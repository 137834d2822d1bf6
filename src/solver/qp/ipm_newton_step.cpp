// Newton step of the interior-point method: per-stage elimination of the inequality and soft
// slack variables into the stage Hessian and gradient, the Riccati solve, and the recovery of
// the eliminated step components.
//
// For one side with slack t = sigma (g(w) - d) + s >= 0, multiplier lam and (soft sides) slack
// s >= 0 with multiplier lam_s, the linearised conditions give
//   dlam = (rc - lam (dt)) / t,   dt = sigma G dw + ds + rt,
//   ds   = (rho_s - a sigma G dw) / Ds,  a = lam / t,  Ds = zq + a + lam_s / s,
// so the side adds a (1 - a / Ds) G^T G to the Hessian and sigma G^T (rho - a rho_s / Ds) to
// the negative gradient, with rho = (rc - lam rt) / t and rho_s = -rs + rho + rcs / s.
#include <algorithm>
#include <limits>

#include "solver/qp/riccati_qp_solver.hpp"
#include "solver/qp/small_dense_kernels.hpp"

namespace codrive::solver {

bool RiccatiQpSolver::factorize(const OcpQp& qp) {
  max_row_weight_ = 0.0;
  for (int k = 0; k <= dims_.N; ++k) {
    StageRows& w = rows_[k];
    const int nu = dims_.nu[k], nx = dims_.nx[k], ng = dims_.ng[k];
    const auto weight = [](bool soft, double t, double lam, double sl, double lams, double zq,
                           double& invds) {
      const double a = lam / t;
      if (!soft) return a;
      const double rest = zq + lams / sl;  // curvature of the soft slack besides this side
      invds = 1.0 / (rest + a);
      return a * rest * invds;
    };
    for (int j = 0; j < w.m; ++j) {
      double wj = 0.0;
      if (w.on_lo[j])
        wj += weight(w.soft_lo[j], w.t_lo[j], w.lam_lo[j], w.s_lo[j], w.lams_lo[j], w.zq_lo[j],
                     w.invds_lo[j]);
      if (w.on_up[j])
        wj += weight(w.soft_up[j], w.t_up[j], w.lam_up[j], w.s_up[j], w.lams_up[j], w.zq_up[j],
                     w.invds_up[j]);
      w.weight[j] = wj;
      max_row_weight_ = std::max(max_row_weight_, wj);
    }
    // Stage Hessian plus G^T diag(weight) G: the box rows add to the diagonal, the general rows
    // C, D through the symmetric products (lower triangle, mirrored).
    Eigen::MatrixXd& Qt = Qt_[k];
    Eigen::MatrixXd& Rt = Rt_[k];
    Qt = qp.Q[k];
    Rt = qp.R[k];
    St_[k] = qp.S[k];
    for (int i = 0; i < nu; ++i) Rt(i, i) += w.weight[i];
    for (int i = 0; i < nx; ++i) Qt(i, i) += w.weight[nu + i];
    if (ng > 0) {
      const double* wg = w.weight.data() + nu + nx;
      for (int j = 0; j < nx; ++j)
        for (int i = 0; i < ng; ++i) w.WC(i, j) = wg[i] * qp.C[k](i, j);
      if (w.has_d)
        for (int j = 0; j < nu; ++j)
          for (int i = 0; i < ng; ++i) w.WD(i, j) = wg[i] * qp.D[k](i, j);
      kernels::symTN(qp.C[k], w.WC, Qt);
      if (w.has_d) {
        kernels::gemmTN(qp.D[k], w.WC, St_[k]);
        kernels::symTN(qp.D[k], w.WD, Rt);
      }
    }
  }
  return riccati_.factorize(qp.A, qp.B, Qt_, Rt_, St_, settings_.regularization,
                            settings_.max_regularization);
}

void RiccatiQpSolver::setComplementarityRhs(double sigma_mu, bool corrector) {
  for (StageRows& w : rows_) {
    for (int j = 0; j < w.m; ++j) {
      if (w.on_lo[j]) {
        w.rc_lo[j] = sigma_mu - w.lam_lo[j] * w.t_lo[j] - (corrector ? w.dlam_lo[j] * w.dt_lo[j] : 0.0);
        if (w.soft_lo[j])
          w.rcs_lo[j] =
              sigma_mu - w.lams_lo[j] * w.s_lo[j] - (corrector ? w.dlams_lo[j] * w.ds_lo[j] : 0.0);
      }
      if (w.on_up[j]) {
        w.rc_up[j] = sigma_mu - w.lam_up[j] * w.t_up[j] - (corrector ? w.dlam_up[j] * w.dt_up[j] : 0.0);
        if (w.soft_up[j])
          w.rcs_up[j] =
              sigma_mu - w.lams_up[j] * w.s_up[j] - (corrector ? w.dlams_up[j] * w.ds_up[j] : 0.0);
      }
    }
  }
}

void RiccatiQpSolver::computeStep(const OcpQp& qp, bool refine) {
  const int N = dims_.N;
  // Condensed right-hand side of every stage.
  for (int k = 0; k <= N; ++k) {
    StageRows& w = rows_[k];
    const int nu = dims_.nu[k], nx = dims_.nx[k];
    const auto rhs = [](bool soft, double t, double lam, double sl, double lams, double rt,
                        double rs, double rc, double rcs, double invds, double& rhos) {
      const double rho = (rc - lam * rt) / t;
      if (!soft) return rho;
      rhos = -rs + rho + rcs / sl;
      return rho - (lam / t) * rhos * invds;
    };
    for (int j = 0; j < w.m; ++j) {
      double rj = 0.0;
      if (w.on_lo[j])
        rj += rhs(w.soft_lo[j], w.t_lo[j], w.lam_lo[j], w.s_lo[j], w.lams_lo[j], w.rt_lo[j],
                  w.rs_lo[j], w.rc_lo[j], w.rcs_lo[j], w.invds_lo[j], w.rhos_lo[j]);
      if (w.on_up[j])
        rj -= rhs(w.soft_up[j], w.t_up[j], w.lam_up[j], w.s_up[j], w.lams_up[j], w.rt_up[j],
                  w.rs_up[j], w.rc_up[j], w.rcs_up[j], w.invds_up[j], w.rhos_up[j]);
      w.rho[j] = rj;
    }
    const double* rho_g = w.rho.data() + nu + nx;
    rt_[k] = rstat_u_[k] - w.rho.head(nu);
    if (w.has_d) kernels::gemvT(qp.D[k], rho_g, rt_[k].data(), -1.0);
    if (k == 0 && dims_.fixed_initial_state) {
      qt_[k].setZero();  // x_0 is not a variable
    } else {
      qt_[k] = rstat_x_[k] - w.rho.segment(nu, nx);
      kernels::gemvT(qp.C[k], rho_g, qt_[k].data(), -1.0);
    }
    if (k < N) bt_[k] = rdyn_[k];  // dx_{k+1} = A dx + B du + (A x + B u + b - x_{k+1})
  }

  riccati_.solve(qp.A, qp.B, qt_, rt_, bt_, dx_, du_, dpi_);

  // Recover the eliminated components.
  for (int k = 0; k <= N; ++k) {
    StageRows& w = rows_[k];
    evalRows(qp, k, dx_[k], du_[k], w.dg);
    const auto recover = [](bool soft, double sg, double t, double lam, double sl, double lams,
                            double rt, double rc, double rcs, double invds, double rhos,
                            double& dt, double& dlam, double& ds, double& dlams) {
      ds = soft ? (rhos - (lam / t) * sg) * invds : 0.0;
      dt = sg + ds + rt;
      dlam = (rc - lam * dt) / t;
      dlams = soft ? (rcs - lams * ds) / sl : 0.0;
    };
    for (int j = 0; j < w.m; ++j) {
      if (w.on_lo[j])
        recover(w.soft_lo[j], w.dg[j], w.t_lo[j], w.lam_lo[j], w.s_lo[j], w.lams_lo[j], w.rt_lo[j],
                w.rc_lo[j], w.rcs_lo[j], w.invds_lo[j], w.rhos_lo[j], w.dt_lo[j], w.dlam_lo[j],
                w.ds_lo[j], w.dlams_lo[j]);
      if (w.on_up[j])
        recover(w.soft_up[j], -w.dg[j], w.t_up[j], w.lam_up[j], w.s_up[j], w.lams_up[j],
                w.rt_up[j], w.rc_up[j], w.rcs_up[j], w.invds_up[j], w.rhos_up[j], w.dt_up[j],
                w.dlam_up[j], w.ds_up[j], w.dlams_up[j]);
    }
  }
  // Late iterations weigh active rows by lam / t ~ 1e12 and more; the rounding of G dw is then
  // amplified into dlam. Refinement on the unreduced Newton system (whose residual involves no
  // such weights) removes that error with the same factorisation.
  // The predictor only sets the centring and the second-order term: it needs no refinement.
  // Early iterations have moderate weights and an accurate condensed step: no refinement.
  if (max_row_weight_ < settings_.refinement_min_weight) refine = false;
  for (int i = 0; refine && i < settings_.refinement_steps; ++i) {
    if (linearizedResidual(qp) <= settings_.refinement_tolerance * scale_stat_) break;
    refineStep(qp);
  }
}

double RiccatiQpSolver::maxStep() const {
  double alpha = std::numeric_limits<double>::infinity();
  const auto limit = [&alpha](double v, double dv) {
    if (dv < 0.0) alpha = std::min(alpha, -v / dv);
  };
  for (const StageRows& w : rows_) {
    for (int j = 0; j < w.m; ++j) {
      if (w.on_lo[j]) {
        limit(w.t_lo[j], w.dt_lo[j]);
        limit(w.lam_lo[j], w.dlam_lo[j]);
        if (w.soft_lo[j]) {
          limit(w.s_lo[j], w.ds_lo[j]);
          limit(w.lams_lo[j], w.dlams_lo[j]);
        }
      }
      if (w.on_up[j]) {
        limit(w.t_up[j], w.dt_up[j]);
        limit(w.lam_up[j], w.dlam_up[j]);
        if (w.soft_up[j]) {
          limit(w.s_up[j], w.ds_up[j]);
          limit(w.lams_up[j], w.dlams_up[j]);
        }
      }
    }
  }
  return alpha;
}

double RiccatiQpSolver::complementarityAfter(double alpha) const {
  double sum = 0.0;
  const auto pair = [&](double a, double da, double b, double db) {
    sum += (a + alpha * da) * (b + alpha * db);
  };
  for (const StageRows& w : rows_) {
    for (int j = 0; j < w.m; ++j) {
      if (w.on_lo[j]) {
        pair(w.lam_lo[j], w.dlam_lo[j], w.t_lo[j], w.dt_lo[j]);
        if (w.soft_lo[j]) pair(w.lams_lo[j], w.dlams_lo[j], w.s_lo[j], w.ds_lo[j]);
      }
      if (w.on_up[j]) {
        pair(w.lam_up[j], w.dlam_up[j], w.t_up[j], w.dt_up[j]);
        if (w.soft_up[j]) pair(w.lams_up[j], w.dlams_up[j], w.s_up[j], w.ds_up[j]);
      }
    }
  }
  return pairs_ > 0 ? sum / pairs_ : 0.0;
}

void RiccatiQpSolver::takeStep(double alpha) {
  for (int k = 0; k <= dims_.N; ++k) {
    if (!(k == 0 && dims_.fixed_initial_state)) x_[k] += alpha * dx_[k];
    u_[k] += alpha * du_[k];
    if (k < dims_.N) pi_[k] += alpha * dpi_[k];
    StageRows& w = rows_[k];
    // Inactive sides have zero steps, so whole-vector updates leave them as they are.
    for (int j = 0; j < w.m; ++j) {
      if (!w.on_lo[j]) w.dt_lo[j] = w.dlam_lo[j] = w.ds_lo[j] = w.dlams_lo[j] = 0.0;
      if (!w.on_up[j]) w.dt_up[j] = w.dlam_up[j] = w.ds_up[j] = w.dlams_up[j] = 0.0;
    }
    w.t_lo += alpha * w.dt_lo;
    w.t_up += alpha * w.dt_up;
    w.lam_lo += alpha * w.dlam_lo;
    w.lam_up += alpha * w.dlam_up;
    w.s_lo += alpha * w.ds_lo;
    w.s_up += alpha * w.ds_up;
    w.lams_lo += alpha * w.dlams_lo;
    w.lams_up += alpha * w.dlams_up;
  }
}

}  // namespace codrive::solver
