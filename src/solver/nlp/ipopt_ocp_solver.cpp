#include "solver/nlp/ipopt_ocp_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <atomic>
#include <chrono>
#include <cmath>

#include "core/parallel_for.hpp"

namespace codrive::solver {
namespace {

using Ipopt::Index;
using Ipopt::Number;

std::string statusName(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS: return "optimal";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "acceptable";
    case Ipopt::MAXITER_EXCEEDED: return "max_iterations";
    case Ipopt::CPUTIME_EXCEEDED: return "time_limit";
    case Ipopt::STOP_AT_TINY_STEP: return "tiny_step";
    case Ipopt::LOCAL_INFEASIBILITY: return "infeasible";
    case Ipopt::RESTORATION_FAILURE: return "restoration_failed";
    case Ipopt::DIVERGING_ITERATES: return "diverging";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "step_computation_failed";
    case Ipopt::INVALID_NUMBER_DETECTED: return "invalid_number";
    case Ipopt::USER_REQUESTED_STOP: return "user_stop";
    default: return "internal_error";
  }
}

/// Ipopt's view of an OcpNlp: variables [z_0 .. z_{N-1} (x_N)], constraints per stage
/// [x_{k+1} - F_k(z_k) = 0 ; g_k(z_k)].
class OcpTnlp : public Ipopt::TNLP {
 public:
  OcpTnlp(const OcpNlp& p, IpoptOcpResult& result, int threads)
      : p_(p), res_(result), N_(p.stages()), nx_(p.nx()), nu_(p.nu()), ng_(p.ng()), nz_(p.nz()), threads_(threads) {
    cost_.resize(N_);
    next_.assign(N_, Eigen::VectorXd(nx_));
    g_.assign(N_, Eigen::VectorXd(ng_));
    grad_.assign(N_, Eigen::VectorXd(nz_));
    jnext_.assign(N_, Eigen::MatrixXd(nx_, nz_));
    jg_.assign(N_, Eigen::MatrixXd(ng_, nz_));
    z_.assign(N_, Eigen::VectorXd(nz_));
  }

  Index numVars() const { return N_ * nz_ + (p_.periodic() ? 0 : nx_); }
  Index rowsPerStage() const { return nx_ + ng_; }
  Index nextStateColumn(int k) const { return (k + 1 == N_ && p_.periodic()) ? 0 : (k + 1) * nz_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = numVars();
    m = N_ * rowsPerStage();
    nnz_jac = N_ * (nx_ * nz_ + nx_ + ng_ * nz_);
    nnz_h = N_ * nz_ * (nz_ + 1) / 2;
    style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    Eigen::VectorXd zl(nz_), zh(nz_), gl(ng_), gh(ng_);
    for (int k = 0; k < N_; ++k) {
      p_.stageBounds(k, zl, zh, gl, gh);
      for (int i = 0; i < nz_; ++i) {
        x_l[k * nz_ + i] = zl(i);
        x_u[k * nz_ + i] = zh(i);
      }
      const Index r = k * rowsPerStage();
      for (int i = 0; i < nx_; ++i) g_l[r + i] = g_u[r + i] = 0.0;
      for (int i = 0; i < ng_; ++i) {
        g_l[r + nx_ + i] = gl(i);
        g_u[r + nx_ + i] = gh(i);
      }
    }
    if (!p_.periodic()) {
      Eigen::VectorXd xl(nx_), xh(nx_);
      xl.setConstant(-1e20);
      xh.setConstant(1e20);
      p_.terminalBounds(xl, xh);
      for (int i = 0; i < nx_; ++i) {
        x_l[N_ * nz_ + i] = xl(i);
        x_u[N_ * nz_ + i] = xh(i);
      }
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index m, bool init_lambda,
                          Number*) override {
    if (init_z || init_lambda) return false;
    Eigen::VectorXd z(nz_);
    for (int k = 0; k < N_; ++k) {
      p_.initialGuess(k, z);
      for (int i = 0; i < nz_; ++i) x[k * nz_ + i] = z(i);
    }
    if (!p_.periodic()) {
      Eigen::VectorXd xt(nx_);
      p_.initialTerminalGuess(xt);
      for (int i = 0; i < nx_; ++i) x[N_ * nz_ + i] = xt(i);
    }
    return true;
  }

  void load(const Number* x) {
    for (int k = 0; k < N_; ++k) z_[k] = Eigen::Map<const Eigen::VectorXd>(x + k * nz_, nz_);
  }
  bool values(bool new_x, const Number* x) {
    if (!new_x && have_values_) return ok_values_;
    load(x);
    have_jac_ = false;
    std::atomic<bool> ok{true};
    core::parallelFor(N_, threads_, [&](int k) {
      p_.evalStage(k, z_[k], cost_[k], next_[k], g_[k]);
      if (!(std::isfinite(cost_[k]) && next_[k].allFinite() && g_[k].allFinite())) ok = false;
    });
    have_values_ = true;
    ok_values_ = ok;
    return ok;
  }
  bool jacobians(bool new_x, const Number* x) {
    if (new_x) have_values_ = have_jac_ = false;
    if (have_jac_) return ok_jac_;
    if (!have_values_) values(true, x);
    std::atomic<bool> ok{true};
    core::parallelFor(N_, threads_, [&](int k) {
      p_.evalStageJacobian(k, z_[k], grad_[k], jnext_[k], jg_[k]);
      if (!(grad_[k].allFinite() && jnext_[k].allFinite() && jg_[k].allFinite())) ok = false;
    });
    have_jac_ = true;
    ok_jac_ = ok;
    return ok;
  }

  bool eval_f(Index, const Number* x, bool new_x, Number& obj) override {
    if (!values(new_x, x)) return false;
    obj = 0.0;
    for (int k = 0; k < N_; ++k) obj += cost_[k];
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad) override {
    if (!jacobians(new_x, x)) return false;
    for (Index i = 0; i < n; ++i) grad[i] = 0.0;
    for (int k = 0; k < N_; ++k)
      for (int i = 0; i < nz_; ++i) grad[k * nz_ + i] = grad_[k](i);
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    if (!values(new_x, x)) return false;
    for (int k = 0; k < N_; ++k) {
      const Index r = k * rowsPerStage();
      const Index c = nextStateColumn(k);
      for (int i = 0; i < nx_; ++i) g[r + i] = x[c + i] - next_[k](i);
      for (int i = 0; i < ng_; ++i) g[r + nx_ + i] = g_[k](i);
    }
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele, Index* irow, Index* jcol,
                  Number* values) override {
    Index e = 0;
    if (values == nullptr) {
      for (int k = 0; k < N_; ++k) {
        const Index r = k * rowsPerStage();
        for (int i = 0; i < nx_; ++i) {
          for (int j = 0; j < nz_; ++j) irow[e] = r + i, jcol[e++] = k * nz_ + j;
          irow[e] = r + i, jcol[e++] = nextStateColumn(k) + i;
        }
        for (int i = 0; i < ng_; ++i)
          for (int j = 0; j < nz_; ++j) irow[e] = r + nx_ + i, jcol[e++] = k * nz_ + j;
      }
      return true;
    }
    if (!jacobians(new_x, x)) return false;
    for (int k = 0; k < N_; ++k) {
      for (int i = 0; i < nx_; ++i) {
        for (int j = 0; j < nz_; ++j) values[e++] = -jnext_[k](i, j);
        values[e++] = 1.0;
      }
      for (int i = 0; i < ng_; ++i)
        for (int j = 0; j < nz_; ++j) values[e++] = jg_[k](i, j);
    }
    return true;
  }

  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda, bool,
              Index nele, Index* irow, Index* jcol, Number* values) override {
    const Index per = nz_ * (nz_ + 1) / 2;
    if (values == nullptr) {
      Index e = 0;
      for (int k = 0; k < N_; ++k)
        for (int i = 0; i < nz_; ++i)
          for (int j = 0; j <= i; ++j) irow[e] = k * nz_ + i, jcol[e++] = k * nz_ + j;
      return true;
    }
    if (new_x) {
      load(x);
      have_values_ = have_jac_ = false;
    }
    std::atomic<bool> ok{true};
    core::parallelFor(N_, threads_, [&](int k) {
      const Index r = k * rowsPerStage();
      // Rows are x_{k+1} - F_k: the Lagrangian holds -lambda^T F_k.
      Eigen::VectorXd lam_next = -Eigen::Map<const Eigen::VectorXd>(lambda + r, nx_);
      Eigen::VectorXd lam_g = Eigen::Map<const Eigen::VectorXd>(lambda + r + nx_, ng_);
      Eigen::MatrixXd h(nz_, nz_);
      p_.evalStageHessian(k, z_[k], obj_factor, lam_next, lam_g, h);
      Index e = k * per;
      for (int i = 0; i < nz_; ++i)
        for (int j = 0; j <= i; ++j) values[e++] = h(i, j);
      if (!h.allFinite()) ok = false;
    });
    return ok;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index m,
                         const Number* g, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    res_.status = statusName(status);
    res_.objective = obj;
    res_.z.assign(N_, Eigen::VectorXd(nz_));
    for (int k = 0; k < N_; ++k) res_.z[k] = Eigen::Map<const Eigen::VectorXd>(x + k * nz_, nz_);
    if (!p_.periodic()) res_.x_terminal = Eigen::Map<const Eigen::VectorXd>(x + N_ * nz_, nx_);
    // Largest violation of any constraint or bound at the returned point.
    std::vector<Number> xl(n), xu(n), gl(m), gu(m);
    get_bounds_info(n, xl.data(), xu.data(), m, gl.data(), gu.data());
    using Kind = IpoptOcpResult::Violation::Kind;
    double viol = 0.0;
    auto note = [&](double v, Kind kind, Index stage, Index index) {
      if (v <= viol) return;
      viol = v;
      res_.worst = {kind, static_cast<int>(stage), static_cast<int>(index)};
    };
    for (Index i = 0; i < n; ++i) {
      const Index k = i / nz_;
      note(std::max(xl[i] - x[i], x[i] - xu[i]), k < N_ ? Kind::kStageBound : Kind::kTerminalBound, k, i % nz_);
    }
    for (Index i = 0; i < m; ++i) {
      const Index k = i / rowsPerStage(), row = i % rowsPerStage();
      note(std::max(gl[i] - g[i], g[i] - gu[i]), row < nx_ ? Kind::kDynamics : Kind::kPathConstraint, k,
           row < nx_ ? row : row - nx_);
    }
    res_.max_constraint_violation = viol;
  }

 private:
  const OcpNlp& p_;
  IpoptOcpResult& res_;
  const int N_, nx_, nu_, ng_, nz_, threads_;
  std::vector<double> cost_;
  std::vector<Eigen::VectorXd> next_, g_, grad_, z_;
  std::vector<Eigen::MatrixXd> jnext_, jg_;
  bool have_values_ = false, have_jac_ = false, ok_values_ = false, ok_jac_ = false;
};

}  // namespace

IpoptOcpResult solveWithIpopt(const OcpNlp& problem, const IpoptSettings& settings) {
  IpoptOcpResult result;
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new OcpTnlp(problem, result, settings.threads);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetNumericValue("tol", settings.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", settings.constraint_tolerance);
  app->Options()->SetNumericValue("max_cpu_time", settings.max_cpu_time_s);
  app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
  app->Options()->SetIntegerValue("print_level", settings.print_level);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  if (settings.print_level >= 5) app->Options()->SetStringValue("print_timing_statistics", "yes");
  app->Options()->SetStringValue("mu_strategy", "monotone");  // robust on the degenerate optima of speed-limited laps
  app->Options()->SetStringValue("nlp_scaling_method", "none");  // problems pass scaled variables
  app->Options()->SetStringValue("fixed_variable_treatment", "make_parameter");
  // MUMPS' default reserve (+1000 %) makes it clear hundreds of MB per factorisation; Ipopt
  // enlarges the workspace by itself if a factorisation runs short.
  app->Options()->SetIntegerValue("mumps_mem_percent", 50);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.status = "ipopt_initialisation_failed";
    return result;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.ipopt_status = static_cast<int>(status);
  result.optimal = status == Ipopt::Solve_Succeeded;
  if (auto stats = app->Statistics(); Ipopt::IsValid(stats)) result.iterations = stats->IterationCount();
  if (result.status.empty()) result.status = "ipopt_error";
  return result;
}

}  // namespace codrive::solver
