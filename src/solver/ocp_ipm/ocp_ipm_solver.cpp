#include "solver/ocp_ipm/ocp_ipm_solver.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/parallel_for.hpp"
#include "solver/ocp_ipm/bounded_block.hpp"
#include "solver/ocp_ipm/filter.hpp"
#include "solver/ocp_ipm/stage_riccati.hpp"

namespace codrive::solver {

namespace {
// Ipopt's constants (Waechter & Biegler 2006, and Ipopt's option defaults).
constexpr double kKappaEpsilon = 10.0;  // barrier problem solved to kappa_eps mu
// The barrier parameter falls linearly (mu <- kappa_mu mu), without Ipopt's superlinear
// mu^1.5: that jump lands the last barrier problems at a tiny mu, where a long lap whose optimum
// chatters (M_tv on the straights) has to change many active bounds at once and the steps stall.
constexpr double kKappaMu = 0.2;
constexpr double kTauMin = 0.99;
constexpr double kKappaSigma = 1e10;
constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-8, kDelta = 1.0, kSTheta = 1.1, kSPhi = 2.3, kEta = 1e-4;
constexpr double kGammaAlpha = 0.05;
constexpr int kMaxSoc = 4;
constexpr int kFilterResetTrigger = 5, kMaxFilterResets = 5;
constexpr double kInfeasibleViolation = 1e-4;  // a failed line search at a larger violation: infeasible
constexpr double kKappaSoc = 0.99;
constexpr double kDeltaW0 = 1e-4, kDeltaWMin = 1e-20, kDeltaWMax = 1e40;
constexpr double kKappaWMinus = 1.0 / 3.0, kKappaWPlus = 8.0, kKappaWPlusFirst = 100.0;
/// Pin of a fixed input (BoundedBlock::pin_stiffness; fixed states keep the default 1e10): stiff
/// against the problem's curvatures, but not so stiff that it sets the scale of the Riccati's
/// singularity test, 1e-12 of the largest diagonal of a stage's input block. At 1e10 that test
/// flagged every input pivot below 1e-2 as singular, every iteration took the inertia correction,
/// and the default circuit without torque vectoring (M_tv fixed at 0) crawled 602 iterations to
/// "acceptable". Taking the input out of the Newton step exactly (Ipopt's make_parameter) solves
/// that circuit too, but sent Norisring's baseline line down another path, to a failed line
/// search after 320 iterations; at 1e6 both are optimal (41 and 172 iterations).
constexpr double kInputPinStiffness = 1e6;
constexpr double kScaleMax = 100.0;
constexpr int kMaxRefinements = 3;
/// a <= b up to the round-off of numbers of the size of `base` (Ipopt's Compare_le).
bool lessEqual(double a, double b, double base) {
  return a - b <= 10.0 * std::numeric_limits<double>::epsilon() * std::abs(base);
}
}  // namespace

struct OcpIpmSolver::Impl {
  const OcpNlp& p;
  OcpIpmSettings set;
  const int N, nx, nu, ng, nz;
  const bool periodic;

  std::vector<BoundedBlock> zb, sb;  // stage variables, slacks of the path rows
  BoundedBlock xb;                   // x_N (non-periodic)
  std::vector<Eigen::VectorXd> pi, y, dpi, dy;
  std::vector<double> cost, cost_t;
  std::vector<Eigen::VectorXd> next, next_t, g, g_t, grad;
  std::vector<Eigen::MatrixXd> jf, jg;  // the Lagrangian's Hessians go straight into kkt.H
  Eigen::MatrixXd JgS;                  // scratch: diag(Sigma_s) J_g of one stage
  std::vector<Eigen::VectorXd> sig_z, sig_s, gb_z, gb_s, res_s;
  Eigen::VectorXd rz;  // scratch: one stage's dual residual
  std::vector<Eigen::VectorXd> dz_save, ds_save, g_soc, c_soc;
  Eigen::VectorXd dxN_save, gb_N, sig_N;
  StageRiccati kkt;
  Filter filter;
  double delta_w_last = 0.0;
  int n_vars = 0, n_cons = 0;

  Impl(const OcpNlp& problem, const OcpIpmSettings& s)
      : p(problem), set(s), N(problem.stages()), nx(problem.nx()), nu(problem.nu()), ng(problem.ng()),
        nz(problem.nz()), periodic(problem.periodic()), kkt(N, nx, nu, periodic) {
    zb.resize(N);
    sb.resize(N);
    for (int k = 0; k < N; ++k) {
      zb[k].resize(nz);
      sb[k].resize(ng);
    }
    xb.resize(periodic ? 0 : nx);
    pi.assign(N + 1, Eigen::VectorXd::Zero(nx));
    dpi = pi;
    y.assign(N, Eigen::VectorXd::Zero(ng));
    dy = y;
    cost.assign(N, 0.0);
    cost_t = cost;
    next.assign(N, Eigen::VectorXd::Zero(nx));
    next_t = next;
    c_soc = next;
    g.assign(N, Eigen::VectorXd::Zero(ng));
    g_t = g;
    g_soc = g;
    sig_s = gb_s = res_s = ds_save = g;
    grad.assign(N, Eigen::VectorXd::Zero(nz));
    sig_z = gb_z = dz_save = grad;
    rz.setZero(nz);
    jf.assign(N, Eigen::MatrixXd::Zero(nx, nz));
    jg.assign(N, Eigen::MatrixXd::Zero(ng, nz));
    JgS.setZero(ng, nz);
    dxN_save.setZero(xb.v.size());
    gb_N.setZero(xb.v.size());
    sig_N.setZero(xb.v.size());
    n_vars = N * (nz + ng) + static_cast<int>(xb.v.size());
    n_cons = N * (nx + ng);
  }

  // ---- the point and its evaluation ---------------------------------------------------------

  /// x_{k+1} as the problem's variables hold it (current point or trial point).
  auto nextState(int k, bool trial) const {
    const BoundedBlock& b = (k + 1 < N) ? zb[k + 1] : (periodic ? zb[0] : xb);
    return (trial ? b.trial : b.v).head(nx);
  }

  bool evalValues(bool trial) {
    std::atomic<bool> ok{true};
    auto& c = trial ? cost_t : cost;
    auto& nx_out = trial ? next_t : next;
    auto& g_out = trial ? g_t : g;
    // Serial: a stage's values cost about a microsecond, less than handing work to a thread.
    core::parallelFor(N, 1, [&](int k) {
      const Eigen::VectorXd& z = trial ? zb[k].trial : zb[k].v;
      p.evalStage(k, z, c[k], nx_out[k], g_out[k]);
      if (!(std::isfinite(c[k]) && nx_out[k].allFinite() && g_out[k].allFinite())) ok = false;
    });
    return ok;
  }

  /// Values, Jacobians and the Hessian of the Lagrangian at the current point and multipliers.
  bool evalDerivatives() {
    std::atomic<bool> ok{true};
    core::parallelFor(N, set.threads, [&](int k) {
      p.evalStageDerivatives(k, zb[k].v, 1.0, pi[k + 1], y[k], cost[k], next[k], g[k], grad[k], jf[k], jg[k],
                             kkt.H[k]);
      if (!(std::isfinite(cost[k]) && next[k].allFinite() && g[k].allFinite() && grad[k].allFinite() &&
            jf[k].allFinite() && jg[k].allFinite() && kkt.H[k].allFinite()))
        ok = false;
    });
    return ok;
  }

  /// theta: 1-norm of the dynamics defects and of g - s.
  double theta(bool trial) const {
    const auto& nxt = trial ? next_t : next;
    const auto& gg = trial ? g_t : g;
    double t = 0.0;
    for (int k = 0; k < N; ++k) {
      t += (nxt[k] - nextState(k, trial)).cwiseAbs().sum();
      t += (gg[k] - (trial ? sb[k].trial : sb[k].v)).cwiseAbs().sum();
    }
    return t;
  }
  double thetaMax() const {
    double t = 0.0;
    for (int k = 0; k < N; ++k) {
      t = std::max(t, (next[k] - nextState(k, false)).cwiseAbs().maxCoeff());
      if (ng > 0) t = std::max(t, (g[k] - sb[k].v).cwiseAbs().maxCoeff());
    }
    return t;
  }
  /// phi: objective plus barrier.
  double phi(bool trial, double mu) const {
    const auto& c = trial ? cost_t : cost;
    double f = 0.0;
    for (int k = 0; k < N; ++k) {
      f += c[k];
      f += zb[k].barrier(trial ? zb[k].trial : zb[k].v, mu);
      f += sb[k].barrier(trial ? sb[k].trial : sb[k].v, mu);
    }
    f += xb.barrier(trial ? xb.trial : xb.v, mu);
    return f;
  }

  // ---- optimality measures ------------------------------------------------------------------

  double dualInfeasibility() {
    double e = 0.0;
    for (int k = 0; k < N; ++k) {
      Eigen::VectorXd& r = rz;
      r = grad[k];
      r.noalias() += jf[k].transpose() * pi[k + 1];
      r.head(nx) -= pi[k];
      r.noalias() += jg[k].transpose() * y[k];
      r -= zb[k].zl;
      r += zb[k].zu;
      e = std::max(e, (r.array() * (1.0 - zb[k].fixed.array())).abs().maxCoeff());  // a fixed variable has no condition
      for (int i = 0; i < ng; ++i) e = std::max(e, std::abs(-y[k](i) - sb[k].zl(i) + sb[k].zu(i)));
    }
    for (int i = 0; i < xb.v.size(); ++i)
      if (xb.fixed(i) == 0.0) e = std::max(e, std::abs(-pi[N](i) - xb.zl(i) + xb.zu(i)));
    return e;
  }
  double complementarity(double mu) const {
    double e = xb.complementarityError(mu);
    for (int k = 0; k < N; ++k) e = std::max({e, zb[k].complementarityError(mu), sb[k].complementarityError(mu)});
    return e;
  }
  void scales(double& sd, double& sc) const {
    double bound_sum = xb.multiplierSum(), eq_sum = 0.0;
    for (int k = 0; k < N; ++k) {
      bound_sum += zb[k].multiplierSum() + sb[k].multiplierSum();
      eq_sum += pi[k + 1].cwiseAbs().sum() + y[k].cwiseAbs().sum();
    }
    sd = std::max(kScaleMax, (bound_sum + eq_sum) / (n_vars + n_cons)) / kScaleMax;
    sc = std::max(kScaleMax, bound_sum / n_vars) / kScaleMax;
  }

  // ---- the Newton step ----------------------------------------------------------------------

  /// Condenses the bounds and slacks into the stage Hessians and gradients (without the
  /// regularisation), and the linearised dynamics into the Riccati inputs.
  void buildNewtonSystem(double mu) {
    for (int k = 0; k < N; ++k) {
      zb[k].sigma(sig_z[k]);
      zb[k].barrierGradient(mu, gb_z[k]);
      sb[k].sigma(sig_s[k]);
      sb[k].barrierGradient(mu, gb_s[k]);
      Eigen::MatrixXd& H = kkt.H[k];  // holds the Lagrangian's Hessian W_k
      H.diagonal() += sig_z[k];
      JgS = sig_s[k].asDiagonal() * jg[k];
      H.noalias() += jg[k].transpose().lazyProduct(JgS);
      kkt.A[k] = jf[k].leftCols(nx);
      kkt.B[k] = jf[k].rightCols(nu);
      g_soc[k] = g[k] - sb[k].v;
      c_soc[k] = next[k] - nextState(k, false);
      setRightHandSide(k, g_soc[k], c_soc[k]);
    }
    if (!periodic) {
      xb.sigma(sig_N);
      kkt.H_terminal.setZero();
      kkt.H_terminal.diagonal() = sig_N;
      xb.barrierGradient(mu, gb_N);
      kkt.h_terminal = gb_N;
    }
  }
  /// h_k and c_k for the residuals (g - s) and (F - x_next) given.
  void setRightHandSide(int k, const Eigen::VectorXd& g_res, const Eigen::VectorXd& c_res) {
    res_s[k] = sig_s[k].cwiseProduct(g_res) + gb_s[k];
    kkt.h[k] = grad[k] + gb_z[k];
    kkt.h[k].noalias() += jg[k].transpose() * res_s[k];
    kkt.c[k] = c_res;
  }

  /// Factorises with the smallest regularisation delta_w that gives the right inertia (Ipopt's
  /// inertia correction). Returns false when none does.
  bool factorWithInertiaCorrection(double& delta_w) {
    double applied = 0.0;  // the regularisation now on the diagonals of kkt.H
    auto load = [&](double d) {
      for (int k = 0; k < N; ++k) kkt.H[k].diagonal().array() += d - applied;
      if (!periodic) kkt.H_terminal.diagonal().array() += d - applied;
      applied = d;
    };
    delta_w = 0.0;
    load(0.0);
    if (kkt.factor()) return true;
    if (set.print_level > 1) std::fprintf(stderr, "     wrong inertia at stage %d of %d\n", kkt.failedStage(), N);
    delta_w = delta_w_last == 0.0 ? kDeltaW0 : std::max(kDeltaWMin, kKappaWMinus * delta_w_last);
    while (delta_w <= kDeltaWMax) {
      load(delta_w);
      if (kkt.factor()) {
        delta_w_last = delta_w;
        return true;
      }
      delta_w *= delta_w_last == 0.0 ? kKappaWPlusFirst : kKappaWPlus;
    }
    return false;
  }

  /// Slack, multiplier and bound-multiplier steps from the Riccati solution.
  void recoverStep(double mu) {
    for (int k = 0; k < N; ++k) {
      zb[k].dv = kkt.dz[k];
      sb[k].dv = g_soc[k];
      sb[k].dv.noalias() += jg[k] * kkt.dz[k];
      // y+ = Sigma_s ds + grad barrier(s)
      dy[k] = sig_s[k].cwiseProduct(sb[k].dv) + gb_s[k] - y[k];
      zb[k].multiplierStep(mu);
      sb[k].multiplierStep(mu);
    }
    for (int k = 0; k <= N; ++k) dpi[k] = kkt.pi[k] - pi[k];
    if (!periodic) {
      xb.dv = kkt.dx_terminal;
      xb.multiplierStep(mu);
    }
  }

  double maxPrimalStep(double tau) const {
    double a = xb.maxPrimalStep(tau, 1.0);
    for (int k = 0; k < N; ++k) a = sb[k].maxPrimalStep(tau, zb[k].maxPrimalStep(tau, a));
    return a;
  }
  double maxDualStep(double tau) const {
    double a = xb.maxDualStep(tau, 1.0);
    for (int k = 0; k < N; ++k) a = sb[k].maxDualStep(tau, zb[k].maxDualStep(tau, a));
    return a;
  }
  void setTrial(double alpha) {
    for (int k = 0; k < N; ++k) {
      zb[k].trial = zb[k].v + alpha * zb[k].dv;
      sb[k].trial = sb[k].v + alpha * sb[k].dv;
    }
    xb.trial = xb.v + alpha * xb.dv;
  }
  double barrierDirectionalDerivative() const {
    double d = gb_N.dot(xb.dv);
    for (int k = 0; k < N; ++k) d += (grad[k] + gb_z[k]).dot(zb[k].dv) + gb_s[k].dot(sb[k].dv);
    return d;
  }
  bool tinyStep() const {
    double r = 0.0;
    for (int k = 0; k < N; ++k)
      for (int i = 0; i < nz; ++i) r = std::max(r, std::abs(zb[k].dv(i)) / (1.0 + std::abs(zb[k].v(i))));
    return r < 10.0 * std::numeric_limits<double>::epsilon();
  }
  void saveStep() {
    for (int k = 0; k < N; ++k) {
      dz_save[k] = zb[k].dv;
      ds_save[k] = sb[k].dv;
    }
    dxN_save = xb.dv;
  }
  void restoreStep() {
    for (int k = 0; k < N; ++k) {
      zb[k].dv = dz_save[k];
      sb[k].dv = ds_save[k];
    }
    xb.dv = dxN_save;
  }

  /// Second-order correction: the step for the residual alpha c(x) + c(x + alpha d), solved with
  /// the same factorisation. Leaves the corrected step in the blocks' dv.
  void secondOrderCorrection(double alpha) {
    for (int k = 0; k < N; ++k) {
      c_soc[k] = alpha * c_soc[k] + (next_t[k] - nextState(k, true));
      g_soc[k] = alpha * g_soc[k] + (g_t[k] - sb[k].trial);
      setRightHandSide(k, g_soc[k], c_soc[k]);
    }
    kkt.solveRefined(kMaxRefinements);
    for (int k = 0; k < N; ++k) {
      zb[k].dv = kkt.dz[k];
      sb[k].dv = g_soc[k];
      sb[k].dv.noalias() += jg[k] * kkt.dz[k];
    }
    if (!periodic) xb.dv = kkt.dx_terminal;
  }

  void acceptTrial(double alpha, double alpha_dual, double mu) {
    for (BoundedBlock* b : blocks()) {
      b->v.swap(b->trial);
      b->zl += alpha_dual * b->dzl;
      b->zu += alpha_dual * b->dzu;
      b->clampMultipliers(mu, kKappaSigma);
    }
    for (int k = 0; k <= N; ++k) pi[k] += alpha * dpi[k];
    for (int k = 0; k < N; ++k) y[k] += alpha * dy[k];
    cost.swap(cost_t);
    next.swap(next_t);
    g.swap(g_t);
  }
  std::vector<BoundedBlock*> block_list;
  const std::vector<BoundedBlock*>& blocks() {
    if (block_list.empty()) {
      for (int k = 0; k < N; ++k) block_list.push_back(&zb[k]);
      for (int k = 0; k < N; ++k) block_list.push_back(&sb[k]);
      block_list.push_back(&xb);
    }
    return block_list;
  }

  // ---- start and result ---------------------------------------------------------------------

  bool initialise() {
    Eigen::VectorXd zl(nz), zh(nz), gl(ng), gh(ng);
    for (int k = 0; k < N; ++k) {
      p.stageBounds(k, zl, zh, gl, gh);
      zb[k].setBounds(zl, zh, set.bound_relax, true);
      zb[k].pin_stiffness.tail(nu).setConstant(kInputPinStiffness);
      sb[k].setBounds(gl, gh, set.bound_relax);
      p.initialGuess(k, zb[k].v);
      zb[k].pushInside(set.bound_push);
    }
    if (!periodic) {
      Eigen::VectorXd xl = Eigen::VectorXd::Constant(nx, -1e20), xh = Eigen::VectorXd::Constant(nx, 1e20);
      p.terminalBounds(xl, xh);
      xb.setBounds(xl, xh, set.bound_relax, true);
      p.initialTerminalGuess(xb.v);
      xb.pushInside(set.bound_push);
    }
    if (!evalValues(false)) return false;
    for (int k = 0; k < N; ++k) {
      sb[k].v = g[k];
      sb[k].pushInside(set.bound_push);
    }
    blocks();
    return true;
  }

  void fillResult(OcpIpmResult& r) const {
    r.z.resize(N);
    for (int k = 0; k < N; ++k) r.z[k] = zb[k].v;
    if (!periodic) r.x_terminal = xb.v;
    double f = 0.0;
    for (int k = 0; k < N; ++k) f += cost[k];
    r.objective = f;
    // Largest violation of the original (unrelaxed) constraints and bounds.
    using Kind = OcpIpmResult::Violation::Kind;
    double viol = 0.0;
    auto note = [&](double v, Kind kind, int stage, int index) {
      if (!(v <= viol)) {
        viol = std::isfinite(v) ? v : std::numeric_limits<double>::infinity();
        r.worst = {kind, stage, index};
      }
    };
    Eigen::VectorXd zl(nz), zh(nz), gl(ng), gh(ng);
    for (int k = 0; k < N; ++k) {
      p.stageBounds(k, zl, zh, gl, gh);
      for (int i = 0; i < nz; ++i) note(std::max(zl(i) - zb[k].v(i), zb[k].v(i) - zh(i)), Kind::kStageBound, k, i);
      for (int i = 0; i < ng; ++i) note(std::max(gl(i) - g[k](i), g[k](i) - gh(i)), Kind::kPathConstraint, k, i);
      const Eigen::VectorXd d = next[k] - nextState(k, false);
      for (int i = 0; i < nx; ++i) note(std::abs(d(i)), Kind::kDynamics, k, i);
    }
    if (!periodic) {
      Eigen::VectorXd xl = Eigen::VectorXd::Constant(nx, -1e20), xh = Eigen::VectorXd::Constant(nx, 1e20);
      p.terminalBounds(xl, xh);
      for (int i = 0; i < nx; ++i) note(std::max(xl(i) - xb.v(i), xb.v(i) - xh(i)), Kind::kTerminalBound, N, i);
    }
    r.max_constraint_violation = viol;
  }

  // ---- the iteration ------------------------------------------------------------------------

  using Clock = std::chrono::steady_clock;
  static double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  /// One iteration's filter line search: the current point's measures, and what the search found.
  struct LineSearch {
    double theta_k = 0.0, phi_k = 0.0, dphi = 0.0;  ///< violation, barrier objective, its slope
    double theta_min = 0.0, theta_max = 0.0;         ///< the switching rule's and the filter's bounds
    double alpha = 0.0, alpha_dual = 0.0;            ///< the step lengths tried, then taken
    bool h_type = false;                             ///< the accepted step adds to the filter
    bool filter_rejected = false;                    ///< the last rejected trial point failed the filter itself
    int trials = 0;
  };

  /// Ends the solve: the status, the point and its violation, and the time taken.
  OcpIpmResult finish(OcpIpmResult& r, OcpIpmStatus status, int iter, Clock::time_point t0) const {
    r.status = status;
    r.optimal = status == OcpIpmStatus::kOptimal;
    r.iterations = iter;
    fillResult(r);
    r.solve_time_s = secondsSince(t0);
    if (set.print_level > 0)
      std::fprintf(stderr, "%s after %d iterations, %.3f s: derivatives %.3f s, Newton steps %.3f s, line search %.3f s\n",
                   statusName(status), iter, r.solve_time_s, r.derivatives_s, r.newton_step_s, r.line_search_s);
    return r;
  }

  /// Monotone (Fiacco-McCormick) barrier update: a smaller mu once the barrier problem is
  /// solved to kappa_eps mu.
  void updateBarrier(double& mu, double dual, double primal, double sd, double sc) {
    const double mu_floor = set.tolerance / 10.0;
    while (mu > mu_floor && std::max({dual / sd, primal, complementarity(mu) / sc}) <= kKappaEpsilon * mu) {
      mu = std::max(mu_floor, kKappaMu * mu);
      filter.clear();
    }
  }

  /// The Newton step at mu into the blocks' dv, dpi and dy, and its largest fractions to the
  /// boundary (ls.alpha, ls.alpha_dual). Returns false when no regularisation factorises.
  bool newtonStep(double mu, double tau, double& delta_w, double& step_residual, LineSearch& ls) {
    buildNewtonSystem(mu);
    delta_w = 0.0;
    if (!factorWithInertiaCorrection(delta_w)) return false;
    step_residual = kkt.solveRefined(kMaxRefinements);
    recoverStep(mu);
    ls.alpha = maxPrimalStep(tau);
    ls.alpha_dual = maxDualStep(tau);
    return true;
  }

  /// Smallest step the line search tries before it gives up.
  static double minimumStep(const LineSearch& ls) {
    double alpha_min = kGammaTheta;
    if (ls.dphi < 0.0) {
      alpha_min = std::min(alpha_min, kGammaPhi * ls.theta_k / -ls.dphi);
      if (ls.theta_k <= ls.theta_min)
        alpha_min = std::min(alpha_min, kDelta * std::pow(ls.theta_k, kSTheta) / std::pow(-ls.dphi, kSPhi));
    }
    return std::max(kGammaAlpha * alpha_min, 1e-16);
  }

  /// Whether the filter accepts the trial point (th, ph) of step a; sets ls.h_type and
  /// ls.filter_rejected.
  bool acceptable(LineSearch& ls, double th, double ph, double a) const {
    if (!(th <= ls.theta_max) || !std::isfinite(ph)) {
      ls.filter_rejected = false;
      return false;
    }
    if (!filter.acceptable(th, ph)) {
      ls.filter_rejected = true;
      return false;
    }
    const bool switching = ls.dphi < 0.0 && a * std::pow(-ls.dphi, kSPhi) > kDelta * std::pow(ls.theta_k, kSTheta);
    bool ok;
    if (ls.theta_k <= ls.theta_min && switching) {
      ls.h_type = false;
      ok = lessEqual(ph - ls.phi_k, kEta * a * ls.dphi, ls.phi_k);
    } else {
      ls.h_type = true;
      ok = lessEqual(th, (1.0 - kGammaTheta) * ls.theta_k, ls.theta_k) ||
           lessEqual(ph - ls.phi_k, -kGammaPhi * ls.theta_k, ls.phi_k);
    }
    if (!ok) ls.filter_rejected = false;
    return ok;
  }

  /// The corrected step's multipliers replace the plain step's.
  void recoverCorrectedMultipliers(double mu) {
    for (int k = 0; k < N; ++k) {
      dy[k] = sig_s[k].cwiseProduct(sb[k].dv) + gb_s[k] - y[k];
      zb[k].multiplierStep(mu);
      sb[k].multiplierStep(mu);
    }
    for (int k = 0; k <= N; ++k) dpi[k] = kkt.pi[k] - pi[k];
    if (!periodic) xb.multiplierStep(mu);
  }

  /// Second-order corrections of the full step ls.alpha, up to kMaxSoc while the violation
  /// falls fast enough. An accepted one becomes the step; else the plain step is back for the
  /// backtracking.
  bool secondOrderCorrections(double mu, double tau, LineSearch& ls) {
    saveStep();
    double theta_soc_old = ls.theta_k;
    for (int soc = 0; soc < kMaxSoc; ++soc) {
      secondOrderCorrection(ls.alpha);
      const double a_soc = maxPrimalStep(tau);
      setTrial(a_soc);
      if (!evalValues(true)) break;
      const double th_soc = theta(true);
      if (acceptable(ls, th_soc, phi(true, mu), ls.alpha)) {
        recoverCorrectedMultipliers(mu);
        ls.alpha = a_soc;
        ls.alpha_dual = maxDualStep(tau);
        return true;
      }
      if (th_soc > kKappaSoc * theta_soc_old) break;
      theta_soc_old = th_soc;
    }
    restoreStep();
    return false;
  }

  /// Filter line search with second-order correction, backtracking from ls.alpha. On success the
  /// accepted trial point is in the blocks' trial, its step lengths in ls.
  bool filterLineSearch(double mu, double tau, LineSearch& ls) {
    ls.theta_k = theta(false);
    ls.phi_k = phi(false, mu);
    ls.dphi = barrierDirectionalDerivative();
    bool accepted = false;
    if (tinyStep()) {
      setTrial(ls.alpha);
      accepted = evalValues(true);
    }
    const double alpha_min = minimumStep(ls);
    while (!accepted && ls.alpha >= alpha_min) {
      ++ls.trials;
      setTrial(ls.alpha);
      double th = std::numeric_limits<double>::infinity();
      if (evalValues(true)) {
        th = theta(true);
        accepted = acceptable(ls, th, phi(true, mu), ls.alpha);
      }
      if (!accepted && ls.trials == 1 && std::isfinite(th) && th >= ls.theta_k)
        accepted = secondOrderCorrections(mu, tau, ls);
      if (!accepted) ls.alpha *= 0.5;
    }
    return accepted;
  }

  /// Ipopt's filter reset: when the filter alone has blocked steps in several successive
  /// iterations, it holds stale entries from early in this barrier problem. Then an h-type
  /// iteration's point joins the filter.
  void updateFilter(const LineSearch& ls, int& filter_blocked, int& filter_resets) {
    filter_blocked = ls.trials > 1 && ls.filter_rejected ? filter_blocked + 1 : 0;
    if (filter_blocked >= kFilterResetTrigger && filter_resets < kMaxFilterResets) {
      filter.clear();
      filter_blocked = 0;
      ++filter_resets;
    }
    if (ls.h_type) filter.add((1.0 - kGammaTheta) * ls.theta_k, ls.phi_k - kGammaPhi * ls.theta_k);
  }

  OcpIpmResult run() {
    OcpIpmResult r;
    const Clock::time_point t0 = Clock::now();
    if (!initialise()) return finish(r, OcpIpmStatus::kNonFinite, 0, t0);
    double mu = set.mu_init;
    filter.clear();
    const double theta0 = theta(false);
    const double theta_max = 1e4 * std::max(1.0, theta0), theta_min = 1e-4 * std::max(1.0, theta0);
    int acceptable_count = 0, filter_blocked = 0, filter_resets = 0;
    for (int iter = 0;; ++iter) {
      auto tic = Clock::now();
      if (!evalDerivatives()) return finish(r, OcpIpmStatus::kNonFinite, iter, t0);
      r.derivatives_s += secondsSince(tic);
      double sd, sc;
      scales(sd, sc);
      const double dual = dualInfeasibility(), primal = thetaMax();
      const double error = std::max({dual / sd, primal, complementarity(0.0) / sc});
      r.final_error = error;
      r.final_mu = mu;
      if (error <= set.tolerance && primal <= set.constraint_tolerance) return finish(r, OcpIpmStatus::kOptimal, iter, t0);
      acceptable_count = error <= set.acceptable_tolerance ? acceptable_count + 1 : 0;
      if (acceptable_count >= set.acceptable_iterations) return finish(r, OcpIpmStatus::kAcceptable, iter, t0);
      if (iter >= set.max_iterations) return finish(r, OcpIpmStatus::kMaxIterations, iter, t0);
      if (secondsSince(t0) > set.max_time_s) return finish(r, OcpIpmStatus::kTimeLimit, iter, t0);
      updateBarrier(mu, dual, primal, sd, sc);
      const double tau = std::max(kTauMin, 1.0 - mu);

      tic = Clock::now();
      LineSearch ls;
      ls.theta_min = theta_min;
      ls.theta_max = theta_max;
      double delta_w = 0.0, step_residual = 0.0;
      if (!newtonStep(mu, tau, delta_w, step_residual, ls)) return finish(r, OcpIpmStatus::kLinearSolverFailed, iter, t0);
      r.newton_step_s += secondsSince(tic);
      tic = Clock::now();
      if (!filterLineSearch(mu, tau, ls)) {
        // No restoration phase: a point that violates the constraints clearly and admits no step
        // that reduces the violation is taken as locally infeasible; elsewhere the line search
        // has failed.
        return finish(r, primal > kInfeasibleViolation ? OcpIpmStatus::kInfeasible : OcpIpmStatus::kRestorationFailed,
                      iter, t0);
      }
      r.line_search_s += secondsSince(tic);
      updateFilter(ls, filter_blocked, filter_resets);
      if (set.print_level > 0)
        std::fprintf(stderr, "%4d f %+.8e th %.2e du %.2e mu %.1e dw %.1e a %.2e ad %.2e ls %d res %.1e\n", iter,
                     ls.phi_k, primal, dual, mu, delta_w, ls.alpha, ls.alpha_dual, ls.trials, step_residual);
      acceptTrial(ls.alpha, ls.alpha_dual, mu);
    }
  }
};

OcpIpmSolver::OcpIpmSolver(const OcpNlp& problem, const OcpIpmSettings& settings)
    : impl_(std::make_unique<Impl>(problem, settings)) {}
OcpIpmSolver::~OcpIpmSolver() = default;
OcpIpmResult OcpIpmSolver::solve() { return impl_->run(); }

}  // namespace codrive::solver
