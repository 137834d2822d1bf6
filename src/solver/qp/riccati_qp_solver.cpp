#include "solver/qp/riccati_qp_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "solver/qp/small_dense_kernels.hpp"

namespace codrive::solver {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

RiccatiQpSolver::RiccatiQpSolver(const OcpQpDims& dims, const QpSettings& settings)
    : dims_(dims), settings_(settings), riccati_(dims), best_(dims) {
  const int N = dims_.N;
  for (int k = 0; k <= N; ++k) {
    const int nx = dims_.nx[k], nu = dims_.nu[k], ng = dims_.ng[k];
    const int m = dims_.rows(k);
    const int nx1 = k < N ? dims_.nx[k + 1] : 0;
    StageRows w;
    w.m = m;
    for (Eigen::VectorXd* v : {&w.sign, &w.d, &w.z, &w.zq, &w.t, &w.lam, &w.s, &w.lams, &w.dt, &w.dlam,
                               &w.ds, &w.dlams, &w.rt, &w.rs, &w.rc, &w.rcs, &w.invds, &w.rhos, &w.rsl,
                               &w.kept_dt, &w.kept_dlam, &w.kept_ds, &w.kept_dlams, &w.inv_t, &w.a, &w.inv_s})
      v->setZero(2 * m);  // at most both sides of every row
    for (Eigen::VectorXd* v : {&w.g, &w.dg, &w.dgc, &w.kept_dg, &w.weight, &w.rho, &w.lam_row}) v->setZero(m);
    w.row.assign(2 * m, 0);
    w.upper.assign(2 * m, 0);
    w.WC.setZero(ng, nx);
    w.WD.setZero(ng, nu);
    rows_.push_back(std::move(w));
    for (auto* v : {&x_, &dx_, &kept_dx_, &qt_, &rstat_x_, &ray_x_}) v->push_back(Eigen::VectorXd::Zero(nx));
    for (auto* v : {&u_, &du_, &kept_du_, &rt_, &rstat_u_, &ray_u_}) v->push_back(Eigen::VectorXd::Zero(nu));
    for (auto* v : {&lin_res_x_, &cx_}) v->push_back(Eigen::VectorXd::Zero(nx));
    for (auto* v : {&lin_res_u_, &cu_}) v->push_back(Eigen::VectorXd::Zero(nu));
    if (k < N)
      for (auto* v : {&pi_, &dpi_, &kept_dpi_, &bt_, &rdyn_, &lin_res_d_, &cpi_})
        v->push_back(Eigen::VectorXd::Zero(nx1));
    Qt_.push_back(Eigen::MatrixXd::Zero(nx, nx));
    Rt_.push_back(Eigen::MatrixXd::Zero(nu, nu));
    St_.push_back(Eigen::MatrixXd::Zero(nu, nx));
  }
}

QpStatus RiccatiQpSolver::solve(const OcpQp& qp, OcpQpSolution& sol) {
  const Clock::time_point start = Clock::now();
  const double start_deadline_clock = clockSeconds(settings_.clock);
  stats_ = QpStats{};
  if (!checkData(qp)) return finish(QpStatus::NumericalFailure, "data not finite or wrong size", start);
  if (!loadRows(qp)) return finish(QpStatus::Infeasible, "contradictory hard bounds", start);
  initialize(qp, sol);

  const QpSettings& s = settings_;
  double primal_reference = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (int it = 0;; ++it) {
    stats_.iterations = it;
    bool fresh = false;
    if (!residualsAt(qp, it, fresh)) return finish(QpStatus::NumericalFailure, "non-finite iterate", start);
    const QpResiduals& res = stats_.residuals;
    if (fresh && converged(res)) {
      writeSolution(qp, sol);
      return finish(QpStatus::Solved, "converged", start);
    }
    trackPrimalProgress(res, primal_reference, stalled);
    if (hardConstraintsInfeasible(stalled)) {
      writeSolution(qp, sol);
      return finish(QpStatus::Infeasible, "hard constraints cannot be met", start);
    }
    const bool deadline_set = std::isfinite(s.time_limit_s);
    if (deadline_set) trackBestIterate(qp, it, res);
    if (it >= s.max_iterations) {
      if (!fresh) computeResiduals(qp);  // the statistics report the returned point's
      writeSolution(qp, sol);
      return finish(QpStatus::MaxIterations, "iteration limit", start);
    }
    if (deadline_set && clockSeconds(s.clock) - start_deadline_clock > s.time_limit_s) {
      writeBestIterate(qp, sol);
      return finish(QpStatus::Deadline, "deadline", start);
    }

    const Clock::time_point linear_algebra = Clock::now();
    if (!factorize(qp)) return finish(QpStatus::NumericalFailure, "KKT matrix not positive definite", start);
    stats_.regularization = std::max(stats_.regularization, riccati_.usedRegularization());
    const double alpha = predictorCorrectorStep(qp);
    stats_.riccati_time_s += secondsSince(linear_algebra);
    last_alpha_ = alpha;
    takeStep(alpha);
  }
}

QpStatus RiccatiQpSolver::finish(QpStatus status, const char* message, Clock::time_point start) {
  stats_.status = status;
  stats_.message = message;
  stats_.mu = mu_;
  stats_.regularization = std::max(stats_.regularization, riccati_.usedRegularization());
  stats_.solve_time_s = secondsSince(start);
  return status;
}

bool RiccatiQpSolver::primalFeasible(const QpResiduals& r) const {
  return r.equality <= settings_.tol_equality * scale_eq_ && r.inequality <= settings_.tol_inequality * scale_ineq_;
}

bool RiccatiQpSolver::converged(const QpResiduals& r) const {
  return primalFeasible(r) && r.stationarity <= settings_.tol_stationarity * scale_stat_ &&
         r.complementarity <= settings_.tol_complementarity;
}

bool RiccatiQpSolver::residualsAt(const OcpQp& qp, int it, bool& fresh) {
  // Updated residuals steer the iteration; convergence is only ever declared on computed ones.
  fresh = !(it > 0 && updateResiduals(last_alpha_));
  if (fresh) return computeResiduals(qp);
  if (!converged(stats_.residuals)) return true;
  fresh = true;
  return computeResiduals(qp);
}

void RiccatiQpSolver::trackPrimalProgress(const QpResiduals& res, double& primal_reference, int& stalled) const {
  // A primal point within the tolerances is feasible: it does not stall, however large the
  // multipliers (heavily penalised soft rows make them so).
  const double primal = std::max(res.equality / scale_eq_, res.inequality / scale_ineq_);
  if (primal < 0.5 * primal_reference || primalFeasible(res)) {
    primal_reference = primal;
    stalled = 0;
  } else {
    ++stalled;
  }
}

bool RiccatiQpSolver::hardConstraintsInfeasible(int stalled) const {
  // Large multipliers alone are no sign: heavily penalised soft rows make them so on feasible
  // QPs. They must also nearly be a ray: their own part of the stationarity (on a soft side
  // lam + lam_s, which vanishes along a ray) small against their size.
  const QpSettings& s = settings_;
  const bool diverging = multiplier_norm_ >= s.min_infeasibility_multiplier && ray_gap_ > 0.0 &&
                         ray_residual_ <= s.stall_ray_tolerance * multiplier_norm_;
  return infeasibilityCertified() || (diverging && stalled >= s.stall_iterations);
}

void RiccatiQpSolver::trackBestIterate(const OcpQp& qp, int it, const QpResiduals& res) {
  const double merit = std::max({res.stationarity / scale_stat_, res.equality / scale_eq_,
                                 res.inequality / scale_ineq_, res.complementarity});
  if (it == 0 || merit < best_merit_) {
    best_merit_ = merit;
    best_residuals_ = res;
    best_mu_ = mu_;
    best_is_current_ = true;  // copied only once a worse iterate follows it
  } else if (best_is_current_) {
    writeSolution(qp, best_, last_alpha_);  // the previous iterate: one step back
    best_is_current_ = false;
  }
}

void RiccatiQpSolver::writeBestIterate(const OcpQp& qp, OcpQpSolution& sol) {
  if (best_is_current_) {
    writeSolution(qp, sol);
  } else {
    for (int k = 0; k <= dims_.N; ++k) {
      sol.x[k] = best_.x[k];
      sol.u[k] = best_.u[k];
      if (k < dims_.N) sol.pi[k] = best_.pi[k];
      sol.lam_lower[k] = best_.lam_lower[k];
      sol.lam_upper[k] = best_.lam_upper[k];
      sol.slack_lower[k] = best_.slack_lower[k];
      sol.slack_upper[k] = best_.slack_upper[k];
    }
  }
  stats_.residuals = best_residuals_;
  mu_ = best_mu_;
}

double RiccatiQpSolver::predictorCorrectorStep(const OcpQp& qp) {
  if (pairs_ == 0) {
    computeStep(qp, true, 0.0, Complementarity::kCentred);  // equality-constrained: one Newton step is exact
    return 1.0;
  }
  const QpSettings& s = settings_;
  // Predictor (affine) step, then Mehrotra's centring and second-order correction.
  computeStep(qp, false, 0.0, Complementarity::kCentred);
  const double alpha_aff = std::min(1.0, maxStep());
  const double mu_aff = complementarityAfter(alpha_aff);
  const double sigma = std::clamp(std::pow(mu_aff / mu_, 3.0), 0.0, 1.0);
  // Never aim far below the tolerance: products pushed to 1e-15 would make lam / t too
  // large for the factorisation while nothing is gained for termination.
  const double target = std::max(sigma * mu_, 0.1 * s.tol_complementarity);
  computeStep(qp, true, target, Complementarity::kMehrotra);
  double step = maxStep();
  // A corrected direction is kept only when it goes clearly further.
  for (int c = 0; c < s.centrality_correctors && step < s.centrality_below_step; ++c) {
    keepStep(true);
    addCentralityCorrection(std::min(1.0, 1.5 * step + 0.1), target);
    computeStep(qp, true, target, Complementarity::kKept);
    const double corrected = maxStep();
    if (!(corrected >= 1.01 * step)) {
      keepStep(false);
      break;
    }
    step = corrected;
  }
  return std::min(1.0, s.fraction_to_boundary * step);
}

void RiccatiQpSolver::initialize(const OcpQp& qp, const OcpQpSolution& sol) {
  const QpSettings& s = settings_;
  const bool warm = s.warm_start;
  for (int k = 0; k <= dims_.N; ++k) {
    if (warm && sol.x[k].allFinite() && sol.u[k].allFinite()) {
      x_[k] = sol.x[k];
      u_[k] = sol.u[k];
    } else {
      x_[k].setZero();
      u_[k].setZero();
    }
    if (k < dims_.N) {
      if (warm && sol.pi[k].allFinite()) pi_[k] = sol.pi[k];
      else pi_[k].setZero();
    }
  }
  if (dims_.fixed_initial_state) x_[0] = qp.x0;

  // Slacks from the primal point, at least `floor` inside. Cold: multipliers on the central
  // path mu0 / t. Warm: the previous multipliers where they exceed that (bounds that were
  // active stay so), which keeps the stationarity residual of the warm point small.
  const double mu0 = warm ? s.warm_start_mu0 : s.mu0;
  const double floor = warm ? std::sqrt(s.warm_start_mu0) : s.min_initial_slack;
  for (int k = 0; k <= dims_.N; ++k) {
    StageRows& w = rows_[k];
    evalRows(qp, k, x_[k], u_[k], w.g);
    for (int i = 0; i < w.n_sides; ++i) {
      const int j = w.row[i];
      const double value = w.sign[i] * (w.g[j] - w.d[i]);
      double lam_prev = (w.upper[i] ? sol.lam_upper : sol.lam_lower)[k][j];
      const double s_prev = (w.upper[i] ? sol.slack_upper : sol.slack_lower)[k][j];
      if (!(lam_prev >= 0.0 && lam_prev < s.infinity)) lam_prev = 0.0;  // NaN or garbage
      w.s[i] = w.lams[i] = 0.0;
      if (i >= w.n_hard) {
        w.s[i] = std::max(floor, floor - value);
        if (warm && s_prev > w.s[i] && s_prev < s.infinity) w.s[i] = s_prev;
        w.t[i] = value + w.s[i];
        w.lams[i] = mu0 / w.s[i];
      } else {
        w.t[i] = std::max(value, floor);
      }
      w.lam[i] = std::max(mu0 / w.t[i], warm ? lam_prev : 0.0);
    }
  }
}

void RiccatiQpSolver::evalRows(const OcpQp& qp, int k, const Eigen::VectorXd& x,
                               const Eigen::VectorXd& u, Eigen::VectorXd& out) const {
  const int nu = dims_.nu[k], nx = dims_.nx[k], ng = dims_.ng[k];
  forStage(k, [&](auto z) {
    using Z = decltype(z);
    using kernels::segmentN;
    segmentN<Z::nu>(out, 0, nu) = segmentN<Z::nu>(u, 0, nu);
    segmentN<Z::nx>(out, nu, nx) = segmentN<Z::nx>(x, 0, nx);
    if (ng == 0) return;
    auto g = segmentN<Z::ng>(out, nu + nx, ng);
    g.setZero();
    kernels::gemvN<Z::ng, Z::nx>(qp.C[k], x.data(), g.data());
    if (rows_[k].has_d) kernels::gemvN<Z::ng, Z::nu>(qp.D[k], u.data(), g.data());
  });
}

void RiccatiQpSolver::writeSolution(const OcpQp& qp, OcpQpSolution& sol, double back) const {
  for (int k = 0; k <= dims_.N; ++k) {
    const bool x_fixed = k == 0 && dims_.fixed_initial_state;  // takeStep leaves it
    if (x_fixed) sol.x[k] = x_[k];
    else sol.x[k] = x_[k] - back * dx_[k];
    sol.u[k] = u_[k] - back * du_[k];
    if (k < dims_.N) sol.pi[k] = pi_[k] - back * dpi_[k];
    const StageRows& w = rows_[k];
    for (auto* v : {&sol.lam_lower[k], &sol.lam_upper[k], &sol.slack_lower[k], &sol.slack_upper[k]}) v->setZero();
    for (int i = 0; i < w.n_sides; ++i) {
      (w.upper[i] ? sol.lam_upper : sol.lam_lower)[k][w.row[i]] = w.lam[i] - back * w.dlam[i];
      if (i >= w.n_hard) (w.upper[i] ? sol.slack_upper : sol.slack_lower)[k][w.row[i]] = w.s[i] - back * w.ds[i];
    }
  }
}

}  // namespace codrive::solver
