#include "solver/sqp/sqp_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace codrive::solver {

const char* toString(SqpStatus s) {
  switch (s) {
    case SqpStatus::Converged: return "converged";
    case SqpStatus::IterationLimit: return "iteration_limit";
    case SqpStatus::Deadline: return "deadline";
    case SqpStatus::QpIterationLimit: return "qp_iteration_limit";
    case SqpStatus::QpDeadline: return "qp_deadline";
    case SqpStatus::Infeasible: return "infeasible";
    case SqpStatus::QpFailure: return "qp_failure";
    case SqpStatus::NonFinite: return "non_finite";
  }
  return "unknown";
}

bool succeeded(SqpStatus s) {
  return s == SqpStatus::Converged || s == SqpStatus::IterationLimit || s == SqpStatus::Deadline;
}

namespace {
OcpQpDims dimsOf(const OcpNlp& p) {
  OcpQpDims d = OcpQpDims::uniform(p.stages(), p.nx(), p.nu(), p.ng(), true);
  d.ng[p.stages()] = 0;
  return d;
}
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// out = V max(Lambda, floor) V^T for the symmetric block a = V Lambda V^T, with `eig` as the
/// decomposition's workspace. The product is coefficient-wise (no temporary, no general product
/// kernel at these sizes). A fixed-size solver (MPC-Curv's 7 states) also takes no heap: about a
/// quarter fewer instructions than the dynamic-size path.
template <class Solver>
void clipEigenvalues(Solver& eig, const Eigen::Ref<const Eigen::MatrixXd>& a, double floor,
                     Eigen::Ref<Eigen::MatrixXd> out) {
  eig.compute(a);
  const auto& v = eig.eigenvectors();
  out = v.lazyProduct(eig.eigenvalues().cwiseMax(floor).asDiagonal() * v.transpose());
}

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
      pool_(std::make_unique<core::WorkerPool>(settings.linearization_threads)),
      lam_g_(shape.stages(), Eigen::VectorXd::Zero(shape.ng())),
      terminal_ws_(shape.nx()) {
  // built in place: a copy of an unused eigen-solver reads its uninitialised status (UBSan)
  ws_.reserve(pool_->threads());
  for (int t = 0; t < pool_->threads(); ++t) ws_.emplace_back(nx_, nu_, ng_);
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

void SqpSolver::linearizeStage(const OcpNlp& p, const std::vector<Eigen::VectorXd>& z, const Eigen::VectorXd& xt, int k,
                               StageWorkspace& w) {
  const Eigen::VectorXd& zk = z[k];
  double cost;
  p.evalStageLinearization(k, zk, cost, w.next, w.g, w.grad, w.jn, w.jg);
  if (settings_.constraint_curvature)
    p.evalStageCurvature(k, zk, lam_g_[k], w.hess);
  else
    p.evalStageCostHessian(k, zk, w.hess);
  // convexify: clip the eigenvalues of the symmetric stage Hessian from below; when the inputs
  // enter separably (no state-input block, diagonal input block) only the state block needs an
  // eigen-decomposition
  w.sym = 0.5 * (w.hess + w.hess.transpose());
  const bool separable = w.sym.bottomLeftCorner(nu_, nx_).isZero(0.0) &&
                         w.sym.bottomRightCorner(nu_, nu_).isDiagonal(0.0);
  if (separable) {
    w.hess.setZero();
    if (nx_ == 7) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 7, 7>> eig;
      clipEigenvalues(eig, w.sym.topLeftCorner(nx_, nx_), settings_.hessian_floor, w.hess.topLeftCorner(nx_, nx_));
    } else {
      clipEigenvalues(w.eig_x, w.sym.topLeftCorner(nx_, nx_), settings_.hessian_floor, w.hess.topLeftCorner(nx_, nx_));
    }
    // the input block keeps the cost's own R: the floor is added to it as a proximal term
    // (a max would replace every input weight below the floor by the floor)
    for (int i = 0; i < nu_; ++i)
      w.hess(nx_ + i, nx_ + i) = std::max(w.sym(nx_ + i, nx_ + i), 0.0) + settings_.hessian_floor;
  } else {
    clipEigenvalues(w.eig, w.sym, settings_.hessian_floor, w.hess);
  }

  qp_.Q[k] = w.hess.topLeftCorner(nx_, nx_);
  qp_.R[k] = w.hess.bottomRightCorner(nu_, nu_);
  qp_.S[k] = w.hess.bottomLeftCorner(nu_, nx_);
  qp_.q[k] = w.grad.head(nx_);
  qp_.r[k] = w.grad.tail(nu_);
  qp_.A[k] = w.jn.leftCols(nx_);
  qp_.B[k] = w.jn.rightCols(nu_);
  const Eigen::VectorXd& xnext = (k + 1 < N_) ? z[k + 1] : xt;
  qp_.b[k] = w.next - xnext.head(nx_);

  p.stageBounds(k, w.zlo, w.zhi, w.glo, w.ghi);
  if (k == 0) {
    qp_.x0 = w.zlo.head(nx_) - zk.head(nx_);  // the fixed (measured) first state
  } else {
    qp_.lbx[k] = w.zlo.head(nx_) - zk.head(nx_);
    qp_.ubx[k] = w.zhi.head(nx_) - zk.head(nx_);
  }
  qp_.lbu[k] = w.zlo.tail(nu_) - zk.tail(nu_);
  qp_.ubu[k] = w.zhi.tail(nu_) - zk.tail(nu_);
  qp_.C[k] = w.jg.leftCols(nx_);
  qp_.D[k] = w.jg.rightCols(nu_);
  qp_.lg[k] = w.glo - w.g;
  qp_.ug[k] = w.ghi - w.g;
  p.softPenalty(k, w.lin, w.quad);
  qp_.soft_g[k].lin_lower = w.lin;
  qp_.soft_g[k].lin_upper = w.lin;
  qp_.soft_g[k].quad_lower = w.quad;
  qp_.soft_g[k].quad_upper = w.quad;
}

void SqpSolver::linearize(const OcpNlp& p, const std::vector<Eigen::VectorXd>& z, const Eigen::VectorXd& xt) {
  pool_->forEach(N_, [&](int k, int thread) { linearizeStage(p, z, xt, k, ws_[thread]); });
  // terminal stage: bounds on x_N, a small curvature keeps its Riccati block positive
  TerminalWorkspace& w = terminal_ws_;
  w.xlo.setConstant(-1e20);
  w.xhi.setConstant(1e20);
  p.terminalBounds(w.xlo, w.xhi);
  qp_.Q[N_].setIdentity();
  qp_.Q[N_] *= settings_.hessian_floor;
  qp_.q[N_].setZero();
  qp_.lbx[N_] = w.xlo - xt;
  qp_.ubx[N_] = w.xhi - xt;
  p.terminalSoftPenalty(w.lin, w.quad);
  qp_.soft_x[N_].lin_lower = w.lin;
  qp_.soft_x[N_].lin_upper = w.lin;
  qp_.soft_x[N_].quad_lower = w.quad;
  qp_.soft_x[N_].quad_upper = w.quad;
}

void SqpSolver::recordViolation() {
  // The QP's rows are [u, x, g]; the stats name a bound by its index i in z = [x; u] as -2 - i.
  stats_.max_violation = 0.0;
  stats_.violated_stage = stats_.violated_row = -1;
  const double none = settings_.qp.tol_inequality;
  for (int k = 0; k < N_; ++k)
    for (int r = 0; r < nu_ + nx_ + ng_; ++r) {
      const double v = std::max(sol_.slack_lower[k](r), sol_.slack_upper[k](r));
      if (v <= std::max(none, stats_.max_violation)) continue;
      stats_.max_violation = v;
      stats_.violated_stage = k;
      stats_.violated_row = r >= nu_ + nx_ ? r - nu_ - nx_ : (r < nu_ ? -2 - (nx_ + r) : -2 - (r - nu_));
    }
}

void SqpSolver::resetDuals() {
  for (auto& v : sol_.pi) v.setZero();
  for (auto& v : lam_g_) v.setZero();
  for (auto* vs : {&sol_.lam_lower, &sol_.lam_upper, &sol_.slack_lower, &sol_.slack_upper})
    for (auto& v : *vs) v.setZero();
}

void SqpSolver::shiftDuals(double stages) {
  const double f = std::max(0.0, stages);
  if (f == 0.0) return;
  // in place, forwards: new stage k reads old stages i >= k only
  const auto shift = [&](std::vector<Eigen::VectorXd>& v, int n) {
    for (int k = 0; k < n; ++k) {
      const double q = k + f;
      const int i = std::min(static_cast<int>(std::floor(q)), n - 1);
      const double w = i + 1 < n ? q - i : 0.0;
      if (i + 1 < n) v[k] = (1.0 - w) * v[i] + w * v[i + 1];  // coefficient-wise: i >= k is safe
      else v[k] = v[n - 1];
    }
  };
  shift(sol_.pi, N_);
  shift(lam_g_, N_);
  for (auto* v : {&sol_.lam_lower, &sol_.lam_upper, &sol_.slack_lower, &sol_.slack_upper}) shift(*v, N_);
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
  const double budget_start = clockSeconds(settings_.qp.clock);
  const auto remaining = [&] { return settings_.time_limit_s - (clockSeconds(settings_.qp.clock) - budget_start); };
  for (int it = 0; it < settings_.max_iterations; ++it) {
    if (it > 0 && remaining() <= 0.0) {
      status = SqpStatus::Deadline;
      break;
    }
    const auto tl = Clock::now();
    linearize(p, z, xt);
    stats_.linearization_time_s += since(tl);
    // warm start the QP at the zero step: the deviation of a converged point is zero
    for (int k = 0; k <= N_; ++k) {
      sol_.x[k].setZero();
      if (k < N_) sol_.u[k].setZero();
    }
    QpSettings qs = settings_.qp;
    qs.time_limit_s = std::min(settings_.qp.time_limit_s, std::max(0.0, remaining()));
    qp_solver_.setSettings(qs);
    const QpStatus qs_status = qp_solver_.solve(qp_, sol_);
    stats_.qp_status = qs_status;
    stats_.qp_iterations += qp_solver_.stats().iterations;
    stats_.qp_time_s += qp_solver_.stats().solve_time_s;
    ++stats_.iterations;
    if (qs_status != QpStatus::Solved) {
      // Out of time after a full iteration: keep that iterate, as any real-time iteration would.
      if (qs_status == QpStatus::Deadline && it > 0) {
        status = SqpStatus::Deadline;
        break;
      }
      switch (qs_status) {
        case QpStatus::MaxIterations: return finish(SqpStatus::QpIterationLimit);
        case QpStatus::Deadline: return finish(SqpStatus::QpDeadline);
        case QpStatus::Infeasible: return finish(SqpStatus::Infeasible);
        default: return finish(SqpStatus::QpFailure);
      }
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
    recordViolation();
    if (step < settings_.step_tolerance) {
      status = SqpStatus::Converged;
      break;
    }
  }
  return finish(status);
}

}  // namespace codrive::solver
