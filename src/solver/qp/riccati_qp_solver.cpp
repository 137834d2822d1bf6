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
    : dims_(dims), settings_(settings), riccati_(dims) {
  const int N = dims_.N;
  for (int k = 0; k <= N; ++k) {
    const int nx = dims_.nx[k], nu = dims_.nu[k], ng = dims_.ng[k];
    const int m = dims_.rows(k);
    const int nx1 = k < N ? dims_.nx[k + 1] : 0;
    StageRows w;
    w.m = m;
    for (Eigen::VectorXd* v :
         {&w.d_lo, &w.d_up, &w.z_lo, &w.z_up, &w.zq_lo, &w.zq_up, &w.t_lo, &w.t_up, &w.lam_lo,
          &w.lam_up, &w.s_lo, &w.s_up, &w.lams_lo, &w.lams_up, &w.dt_lo, &w.dt_up, &w.dlam_lo,
          &w.dlam_up, &w.ds_lo, &w.ds_up, &w.dlams_lo, &w.dlams_up, &w.rt_lo, &w.rt_up, &w.rs_lo,
          &w.rs_up, &w.rc_lo, &w.rc_up, &w.rcs_lo, &w.rcs_up, &w.invds_lo, &w.invds_up,
          &w.rhos_lo, &w.rhos_up, &w.g, &w.dg, &w.weight, &w.rho, &w.lam_row, &w.rsl_lo,
          &w.rsl_up})
      v->setZero(m);
    w.on_lo.assign(m, 0);
    w.on_up.assign(m, 0);
    w.soft_lo.assign(m, 0);
    w.soft_up.assign(m, 0);
    w.WC.setZero(ng, nx);
    w.WD.setZero(ng, nu);
    rows_.push_back(std::move(w));
    for (auto* v : {&x_, &dx_, &qt_, &rstat_x_, &ray_x_}) v->push_back(Eigen::VectorXd::Zero(nx));
    for (auto* v : {&u_, &du_, &rt_, &rstat_u_, &ray_u_}) v->push_back(Eigen::VectorXd::Zero(nu));
    for (auto* v : {&lin_res_x_, &cx_}) v->push_back(Eigen::VectorXd::Zero(nx));
    for (auto* v : {&lin_res_u_, &cu_}) v->push_back(Eigen::VectorXd::Zero(nu));
    if (k < N)
      for (auto* v : {&pi_, &dpi_, &bt_, &rdyn_, &lin_res_d_, &cpi_})
        v->push_back(Eigen::VectorXd::Zero(nx1));
    Qt_.push_back(Eigen::MatrixXd::Zero(nx, nx));
    Rt_.push_back(Eigen::MatrixXd::Zero(nu, nu));
    St_.push_back(Eigen::MatrixXd::Zero(nu, nx));
  }
}

QpStatus RiccatiQpSolver::solve(const OcpQp& qp, OcpQpSolution& sol) {
  const Clock::time_point start = Clock::now();
  stats_ = QpStats{};
  const auto finish = [&](QpStatus status, const char* message) {
    stats_.status = status;
    stats_.message = message;
    stats_.mu = mu_;
    stats_.regularization = std::max(stats_.regularization, riccati_.usedRegularization());
    stats_.solve_time_s = secondsSince(start);
    return status;
  };
  if (!checkData(qp)) return finish(QpStatus::NumericalFailure, "data not finite or wrong size");
  if (!loadRows(qp)) return finish(QpStatus::Infeasible, "contradictory hard bounds");
  initialize(qp, sol);

  const QpSettings& s = settings_;
  double primal_reference = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (int it = 0;; ++it) {
    stats_.iterations = it;
    if (!computeResiduals(qp)) return finish(QpStatus::NumericalFailure, "non-finite iterate");
    const QpResiduals& res = stats_.residuals;
    if (res.stationarity <= s.tol_stationarity * scale_stat_ &&
        res.equality <= s.tol_equality * scale_eq_ &&
        res.inequality <= s.tol_inequality * scale_ineq_ &&
        res.complementarity <= s.tol_complementarity) {
      writeSolution(qp, sol);
      return finish(QpStatus::Solved, "converged");
    }
    // Infeasible hard constraints: a Farkas ray, or primal residuals that stopped shrinking
    // (tiny steps) while the multipliers blow up along a ray with a positive bound gap.
    const double primal = std::max(res.equality / scale_eq_, res.inequality / scale_ineq_);
    if (primal < 0.5 * primal_reference) {
      primal_reference = primal;
      stalled = 0;
    } else {
      ++stalled;
    }
    const bool diverging = multiplier_norm_ >= s.min_infeasibility_multiplier && ray_gap_ > 0.0;
    if (infeasibilityCertified() || (diverging && stalled >= s.stall_iterations)) {
      writeSolution(qp, sol);
      return finish(QpStatus::Infeasible, "hard constraints cannot be met");
    }
    if (it >= s.max_iterations) {
      writeSolution(qp, sol);
      return finish(QpStatus::MaxIterations, "iteration limit");
    }
    if (secondsSince(start) > s.time_limit_s) {
      writeSolution(qp, sol);
      return finish(QpStatus::Timeout, "time limit");
    }

    const Clock::time_point linear_algebra = Clock::now();
    if (!factorize(qp)) return finish(QpStatus::NumericalFailure, "KKT matrix not positive definite");
    stats_.regularization = std::max(stats_.regularization, riccati_.usedRegularization());
    double alpha = 1.0;
    if (pairs_ > 0) {
      // Predictor (affine) step, then Mehrotra's centring and second-order correction.
      setComplementarityRhs(0.0, false);
      computeStep(qp, false);
      const double alpha_aff = std::min(1.0, maxStep());
      const double mu_aff = complementarityAfter(alpha_aff);
      const double sigma = std::clamp(std::pow(mu_aff / mu_, 3.0), 0.0, 1.0);
      // Never aim far below the tolerance: products pushed to 1e-15 would make lam / t too
      // large for the factorisation while nothing is gained for termination.
      setComplementarityRhs(std::max(sigma * mu_, 0.1 * s.tol_complementarity), true);
      computeStep(qp, true);
      alpha = std::min(1.0, s.fraction_to_boundary * maxStep());
    } else {
      computeStep(qp, true);  // equality-constrained: one Newton step is exact
    }
    stats_.riccati_time_s += secondsSince(linear_algebra);
    takeStep(alpha);
  }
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
    const auto side = [&](bool on, bool soft, double value, double lam_prev, double s_prev,
                          double& t, double& lam, double& sl, double& lams) {
      t = 1.0;
      lam = sl = lams = 0.0;
      if (!on) return;
      if (!(lam_prev >= 0.0 && lam_prev < s.infinity)) lam_prev = 0.0;  // NaN or garbage
      if (soft) {
        sl = std::max(floor, floor - value);
        if (warm && s_prev > sl && s_prev < s.infinity) sl = s_prev;
        t = value + sl;
      } else {
        t = std::max(value, floor);
      }
      lam = std::max(mu0 / t, warm ? lam_prev : 0.0);
      if (soft) lams = mu0 / sl;
    };
    for (int j = 0; j < w.m; ++j) {
      side(w.on_lo[j], w.soft_lo[j], w.g[j] - w.d_lo[j], sol.lam_lower[k][j],
           sol.slack_lower[k][j], w.t_lo[j], w.lam_lo[j], w.s_lo[j], w.lams_lo[j]);
      side(w.on_up[j], w.soft_up[j], w.d_up[j] - w.g[j], sol.lam_upper[k][j],
           sol.slack_upper[k][j], w.t_up[j], w.lam_up[j], w.s_up[j], w.lams_up[j]);
    }
  }
}

void RiccatiQpSolver::evalRows(const OcpQp& qp, int k, const Eigen::VectorXd& x,
                               const Eigen::VectorXd& u, Eigen::VectorXd& out) const {
  const int nu = dims_.nu[k], nx = dims_.nx[k], ng = dims_.ng[k];
  out.head(nu) = u;
  out.segment(nu, nx) = x;
  if (ng > 0) {
    double* g = out.data() + nu + nx;
    for (int i = 0; i < ng; ++i) g[i] = 0.0;
    kernels::gemv(qp.C[k], x.data(), g);
    if (rows_[k].has_d) kernels::gemv(qp.D[k], u.data(), g);
  }
}

void RiccatiQpSolver::writeSolution(const OcpQp& qp, OcpQpSolution& sol) const {
  for (int k = 0; k <= dims_.N; ++k) {
    sol.x[k] = x_[k];
    sol.u[k] = u_[k];
    if (k < dims_.N) sol.pi[k] = pi_[k];
    const StageRows& w = rows_[k];
    sol.lam_lower[k] = w.lam_lo;
    sol.lam_upper[k] = w.lam_up;
    sol.slack_lower[k] = w.s_lo;
    sol.slack_upper[k] = w.s_up;
  }
}

}  // namespace codrive::solver
