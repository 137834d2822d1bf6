#include "solver/sqp/sqp_solver.hpp"

#include "solver/qp/ocp_qp_io.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace codrive::solver {

const char* toString(SqpStatus s) {
  switch (s) {
    case SqpStatus::Converged: return "converged";
    case SqpStatus::IterationLimit: return "iteration_limit";
    case SqpStatus::QpFailure: return "qp_failure";
    case SqpStatus::NonFinite: return "non_finite";
  }
  return "unknown";
}

namespace {
OcpQpDims dimsOf(const OcpNlp& p) {
  OcpQpDims d = OcpQpDims::uniform(p.stages(), p.nx(), p.nu(), p.ng(), true);
  d.ng[p.stages()] = 0;
  return d;
}
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

SqpSolver::SqpSolver(const OcpNlp& shape, const SqpSettings& settings)
    : N_(shape.stages()),
      nx_(shape.nx()),
      nu_(shape.nu()),
      ng_(shape.ng()),
      settings_(settings),
      qp_(dimsOf(shape)),
      sol_(dimsOf(shape)),
      qp_solver_(dimsOf(shape), settings.qp),
      zlo_(shape.nz()),
      zhi_(shape.nz()),
      glo_(ng_),
      ghi_(ng_),
      next_(nx_),
      g_(ng_),
      grad_(shape.nz()),
      lin_(ng_),
      quad_(ng_),
      jn_(nx_, shape.nz()),
      jg_(ng_, shape.nz()),
      hess_(shape.nz(), shape.nz()),
      eig_(shape.nz()),
      lam_g_(shape.stages(), Eigen::VectorXd::Zero(shape.ng())) {
  if (const char* dir = std::getenv("CODRIVE_DUMP_QP")) dump_dir_ = dir;
  for (int k = 0; k < N_; ++k) {
    qp_.soft_g[k].lin_lower.setZero(ng_);
    qp_.soft_g[k].lin_upper.setZero(ng_);
    qp_.soft_g[k].quad_lower.setZero(ng_);
    qp_.soft_g[k].quad_upper.setZero(ng_);
  }
  qp_.soft_x[N_].lin_lower.setZero(nx_);
  qp_.soft_x[N_].lin_upper.setZero(nx_);
  qp_.soft_x[N_].quad_lower.setZero(nx_);
  qp_.soft_x[N_].quad_upper.setZero(nx_);
}

void SqpSolver::linearize(const OcpNlp& p, const std::vector<Eigen::VectorXd>& z, const Eigen::VectorXd& xt) {
  const int nz = nx_ + nu_;
  for (int k = 0; k < N_; ++k) {
    const Eigen::VectorXd& zk = z[k];
    double cost;
    p.evalStage(k, zk, cost, next_, g_);
    p.evalStageJacobian(k, zk, grad_, jn_, jg_);
    if (settings_.constraint_curvature)
      p.evalStageCurvature(k, zk, lam_g_[k], hess_);
    else
      p.evalStageCostHessian(k, zk, hess_);
    // convexify: clip the eigenvalues of the symmetric stage Hessian from below
    eig_.compute(0.5 * (hess_ + hess_.transpose()));
    Eigen::VectorXd ev = eig_.eigenvalues().cwiseMax(settings_.hessian_floor);
    hess_.noalias() = eig_.eigenvectors() * ev.asDiagonal() * eig_.eigenvectors().transpose();

    qp_.Q[k] = hess_.topLeftCorner(nx_, nx_);
    qp_.R[k] = hess_.bottomRightCorner(nu_, nu_);
    qp_.S[k] = hess_.bottomLeftCorner(nu_, nx_);
    qp_.q[k] = grad_.head(nx_);
    qp_.r[k] = grad_.tail(nu_);
    qp_.A[k] = jn_.leftCols(nx_);
    qp_.B[k] = jn_.rightCols(nu_);
    const Eigen::VectorXd& xnext = (k + 1 < N_) ? z[k + 1] : xt;
    qp_.b[k] = next_ - xnext.head(nx_);

    p.stageBounds(k, zlo_, zhi_, glo_, ghi_);
    if (k == 0) {
      qp_.x0 = zlo_.head(nx_) - zk.head(nx_);  // the fixed (measured) first state
    } else {
      qp_.lbx[k] = zlo_.head(nx_) - zk.head(nx_);
      qp_.ubx[k] = zhi_.head(nx_) - zk.head(nx_);
    }
    qp_.lbu[k] = zlo_.tail(nu_) - zk.tail(nu_);
    qp_.ubu[k] = zhi_.tail(nu_) - zk.tail(nu_);
    qp_.C[k] = jg_.leftCols(nx_);
    qp_.D[k] = jg_.rightCols(nu_);
    qp_.lg[k] = glo_ - g_;
    qp_.ug[k] = ghi_ - g_;
    p.softPenalty(k, lin_, quad_);
    qp_.soft_g[k].lin_lower = lin_;
    qp_.soft_g[k].lin_upper = lin_;
    qp_.soft_g[k].quad_lower = quad_;
    qp_.soft_g[k].quad_upper = quad_;
  }
  (void)nz;
  // terminal stage: bounds on x_N, a small curvature keeps its Riccati block positive
  Eigen::VectorXd xlo = Eigen::VectorXd::Constant(nx_, -1e20), xhi = Eigen::VectorXd::Constant(nx_, 1e20);
  p.terminalBounds(xlo, xhi);
  qp_.Q[N_].setIdentity();
  qp_.Q[N_] *= settings_.hessian_floor;
  qp_.q[N_].setZero();
  qp_.lbx[N_] = xlo - xt;
  qp_.ubx[N_] = xhi - xt;
  Eigen::VectorXd lin(nx_), quad(nx_);
  p.terminalSoftPenalty(lin, quad);
  qp_.soft_x[N_].lin_lower = lin;
  qp_.soft_x[N_].lin_upper = lin;
  qp_.soft_x[N_].quad_lower = quad;
  qp_.soft_x[N_].quad_upper = quad;
}

void SqpSolver::measureViolation(const OcpNlp& p, const std::vector<Eigen::VectorXd>& z, const Eigen::VectorXd& xt) {
  stats_.max_violation = 0.0;
  stats_.violated_stage = stats_.violated_row = -1;
  for (int k = 0; k < N_; ++k) {
    double cost;
    p.evalStage(k, z[k], cost, next_, g_);
    p.stageBounds(k, zlo_, zhi_, glo_, ghi_);
    for (int i = 0; i < ng_; ++i) {
      const double v = std::max(glo_(i) - g_(i), g_(i) - ghi_(i));
      if (v > stats_.max_violation) stats_.max_violation = v, stats_.violated_stage = k, stats_.violated_row = i;
    }
    for (int i = 0; i < nx_ + nu_; ++i) {
      const double v = std::max(zlo_(i) - z[k](i), z[k](i) - zhi_(i));
      if (v > stats_.max_violation) stats_.max_violation = v, stats_.violated_stage = k, stats_.violated_row = -2 - i;
    }
  }
  (void)xt;
}

SqpStatus SqpSolver::solve(const OcpNlp& p, std::vector<Eigen::VectorXd>& z, Eigen::VectorXd& xt) {
  const auto t0 = Clock::now();
  stats_ = SqpStats{};
  auto finish = [&](SqpStatus s) {
    stats_.status = s;
    stats_.solve_time_s = since(t0);
    return s;
  };
  for (const auto& zk : z)
    if (!zk.allFinite()) return finish(SqpStatus::NonFinite);
  if (!xt.allFinite()) return finish(SqpStatus::NonFinite);

  SqpStatus status = SqpStatus::IterationLimit;
  for (int it = 0; it < settings_.max_iterations; ++it) {
    if (it > 0 && since(t0) > settings_.time_limit_s) break;
    const auto tl = Clock::now();
    linearize(p, z, xt);
    stats_.linearization_time_s += since(tl);
    // warm start the QP at the zero step: the deviation of a converged point is zero
    for (int k = 0; k <= N_; ++k) {
      sol_.x[k].setZero();
      if (k < N_) sol_.u[k].setZero();
    }
    QpSettings qs = settings_.qp;
    qs.time_limit_s = std::max(1e-3, settings_.time_limit_s - since(t0));
    qp_solver_.setSettings(qs);
    if (!dump_dir_.empty() && qp_calls_++ % 100 == 0)  // every 100th QP, for reproduction
      writeOcpQp(qp_, dump_dir_ + "/mpc_qp_" + std::to_string(qp_calls_ / 100) + ".txt");
    const QpStatus qs_status = qp_solver_.solve(qp_, sol_);
    stats_.qp_status = qs_status;
    stats_.qp_iterations += qp_solver_.stats().iterations;
    stats_.qp_time_s += qp_solver_.stats().solve_time_s;
    ++stats_.iterations;
    if (qs_status != QpStatus::Solved && qs_status != QpStatus::MaxIterations) {
      return finish(SqpStatus::QpFailure);
    }
    for (int k = 0; k < N_; ++k)  // multipliers of the general rows g <= 0 (upper side)
      lam_g_[k] = sol_.lam_upper[k].tail(ng_) - sol_.lam_lower[k].tail(ng_);
    double step = 0.0;
    for (int k = 0; k < N_; ++k) {
      const Eigen::VectorXd& dx = (k == 0) ? qp_.x0 : sol_.x[k];
      if (!dx.allFinite() || !sol_.u[k].allFinite()) return finish(SqpStatus::NonFinite);
      z[k].head(nx_) += dx;
      z[k].tail(nu_) += sol_.u[k];
      step = std::max({step, dx.cwiseAbs().maxCoeff(), sol_.u[k].cwiseAbs().maxCoeff()});
    }
    if (!sol_.x[N_].allFinite()) return finish(SqpStatus::NonFinite);
    xt += sol_.x[N_];
    step = std::max(step, sol_.x[N_].cwiseAbs().maxCoeff());
    stats_.step_norm = step;
    if (step < settings_.step_tolerance) {
      status = SqpStatus::Converged;
      break;
    }
  }
  measureViolation(p, z, xt);
  return finish(status);
}

}  // namespace codrive::solver
