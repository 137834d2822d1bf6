#include "identify/block_least_squares.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/parallel_for.hpp"

namespace codrive::identify {
namespace {

/// One block linearised: its residuals and their derivatives by the globals and its locals.
struct BlockLinearisation {
  Eigen::VectorXd r;
  Eigen::MatrixXd jg, jl;
  bool finite = true;
};

double differenceStep(double x) { return 1e-6 * std::max(std::abs(x), 0.1); }

/// Finite-difference linearisation of block w; `central` for the covariance, forward otherwise.
void linearise(const BlockResiduals& f, int w, const Eigen::VectorXd& theta, const Eigen::VectorXd& local,
               bool central, BlockLinearisation& out) {
  out.finite = f.evaluate(w, theta, local, out.r);
  const int m = static_cast<int>(out.r.size());
  out.jg.resize(m, theta.size());
  out.jl.resize(m, local.size());
  if (!out.finite) return;
  Eigen::VectorXd plus, minus;
  const auto column = [&](Eigen::VectorXd& x, int i, const auto& eval, auto col) {
    const double x0 = x(i), h = differenceStep(x0);
    x(i) = x0 + h;
    const bool ok_plus = eval(x, plus);
    if (central) {
      x(i) = x0 - h;
      const bool ok_minus = eval(x, minus);
      x(i) = x0;
      out.finite = out.finite && ok_plus && ok_minus;
      if (out.finite) col = (plus - minus) / (2.0 * h);
    } else {
      x(i) = x0;
      out.finite = out.finite && ok_plus;
      if (out.finite) col = (plus - out.r) / h;
    }
  };
  Eigen::VectorXd t = theta, l = local;
  const auto by_theta = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) { return f.evaluate(w, x, local, r); };
  const auto by_local = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) { return f.evaluate(w, theta, x, r); };
  for (int i = 0; i < t.size() && out.finite; ++i) column(t, i, by_theta, out.jg.col(i));
  for (int i = 0; i < l.size() && out.finite; ++i) column(l, i, by_local, out.jl.col(i));
}

/// The arrow-shaped normal equations, and what eliminating the locals leaves for the globals.
struct NormalEquations {
  Eigen::MatrixXd a_gg;                 ///< sum J_wg^T J_wg
  Eigen::VectorXd a_g;                  ///< sum J_wg^T r_w
  std::vector<Eigen::MatrixXd> b, c;    ///< J_wg^T J_wl, J_wl^T J_wl
  std::vector<Eigen::VectorXd> c_r;     ///< J_wl^T r_w
};

NormalEquations assemble(const std::vector<BlockLinearisation>& lin, int n_globals) {
  NormalEquations ne;
  ne.a_gg = Eigen::MatrixXd::Zero(n_globals, n_globals);
  ne.a_g = Eigen::VectorXd::Zero(n_globals);
  for (const BlockLinearisation& l : lin) {
    ne.a_gg.noalias() += l.jg.transpose() * l.jg;
    ne.a_g.noalias() += l.jg.transpose() * l.r;
    ne.b.push_back(l.jg.transpose() * l.jl);
    ne.c.push_back(l.jl.transpose() * l.jl);
    ne.c_r.push_back(l.jl.transpose() * l.r);
  }
  return ne;
}

Eigen::MatrixXd damped(const Eigen::MatrixXd& m, double lambda) {
  Eigen::MatrixXd out = m;
  const double floor = 1e-12 * std::max(m.diagonal().maxCoeff(), 1e-300);
  for (int i = 0; i < m.rows(); ++i) out(i, i) += lambda * std::max(m(i, i), floor) + floor;
  return out;
}

/// Solves the damped system; held globals get no step. Returns false when S is not positive definite.
bool solveStep(const NormalEquations& ne, double lambda, const std::vector<bool>& held, Eigen::VectorXd& d_theta,
               std::vector<Eigen::VectorXd>& d_local) {
  const int ng = static_cast<int>(ne.a_g.size());
  Eigen::MatrixXd s = damped(ne.a_gg, lambda);
  Eigen::VectorXd rhs = -ne.a_g;
  std::vector<Eigen::LDLT<Eigen::MatrixXd>> c_inv(ne.c.size());
  for (std::size_t w = 0; w < ne.c.size(); ++w) {
    c_inv[w].compute(damped(ne.c[w], lambda));
    const Eigen::MatrixXd cb = c_inv[w].solve(ne.b[w].transpose());  // C^-1 B^T
    s.noalias() -= ne.b[w] * cb;
    rhs.noalias() += cb.transpose() * ne.c_r[w];
  }
  for (int i = 0; i < ng; ++i)
    if (held[i]) {
      s.row(i).setZero();
      s.col(i).setZero();
      s(i, i) = 1.0;
      rhs(i) = 0.0;
    }
  const Eigen::LDLT<Eigen::MatrixXd> s_fact(s);
  if (s_fact.info() != Eigen::Success || !s_fact.isPositive()) return false;
  d_theta = s_fact.solve(rhs);
  for (int i = 0; i < ng; ++i)
    if (held[i]) d_theta(i) = 0.0;
  d_local.resize(ne.c.size());
  for (std::size_t w = 0; w < ne.c.size(); ++w)
    d_local[w] = -c_inv[w].solve(ne.c_r[w] + ne.b[w].transpose() * d_theta);
  return d_theta.allFinite();
}

/// Both covariances of the globals at the solution (central differences).
void covariances(const std::vector<BlockLinearisation>& lin, const std::vector<bool>& fixed, double cost,
                 int residuals, int locals, BlockLmResult& out) {
  const int ng = static_cast<int>(fixed.size());
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(ng, ng);
  std::vector<Eigen::VectorXd> scores;
  for (const BlockLinearisation& l : lin) {
    Eigen::MatrixXd jg = l.jg;
    for (int i = 0; i < ng; ++i)
      if (fixed[i]) jg.col(i).setZero();
    const Eigen::MatrixXd b = jg.transpose() * l.jl;
    const Eigen::LDLT<Eigen::MatrixXd> c(damped(l.jl.transpose() * l.jl, 0.0));
    const Eigen::MatrixXd cb = c.solve(b.transpose());
    s.noalias() += jg.transpose() * jg - b * cb;
    scores.push_back(jg.transpose() * l.r - cb.transpose() * (l.jl.transpose() * l.r));
  }
  const Eigen::MatrixXd s_inv = pseudoInverse(s);
  const int dof = std::max(residuals - out.free_globals - locals, 1);
  out.covariance_classic = (2.0 * cost / dof) * s_inv;
  Eigen::MatrixXd meat = Eigen::MatrixXd::Zero(ng, ng);
  for (const Eigen::VectorXd& g : scores) meat.noalias() += g * g.transpose();
  const double g_count = static_cast<double>(scores.size());
  if (g_count > 1.0) meat *= g_count / (g_count - 1.0);
  out.covariance_blocks = s_inv * meat * s_inv;
}

/// The cost 1/2 |r|^2 at (theta, locals), the blocks evaluated in parallel into buffers kept
/// from call to call; infinite when a block is not finite.
class BlockCost {
 public:
  BlockCost(const BlockResiduals& f, int threads) : f_(f), threads_(threads), r_(f.blocks()), cost_(f.blocks()) {}
  double operator()(const Eigen::VectorXd& theta, const std::vector<Eigen::VectorXd>& locals) {
    core::parallelFor(f_.blocks(), threads_, [&](int w) {
      cost_[w] = f_.evaluate(w, theta, locals[w], r_[w]) ? 0.5 * r_[w].squaredNorm() : INFINITY;
    });
    double sum = 0.0;
    for (double c : cost_) sum += c;
    return std::isfinite(sum) ? sum : INFINITY;
  }

 private:
  const BlockResiduals& f_;
  int threads_;
  std::vector<Eigen::VectorXd> r_;
  std::vector<double> cost_;
};

/// Linearises every block at (theta, locals) in parallel; false when one is not finite.
bool lineariseBlocks(const BlockResiduals& f, const Eigen::VectorXd& theta, const std::vector<Eigen::VectorXd>& locals,
                     bool central, int threads, std::vector<BlockLinearisation>& lin) {
  core::parallelFor(f.blocks(), threads, [&](int w) { linearise(f, w, theta, locals[w], central, lin[w]); });
  return std::all_of(lin.begin(), lin.end(), [](const BlockLinearisation& l) { return l.finite; });
}

/// The globals held for a step: fixed, or at a bound with the gradient pointing out of the box.
std::vector<bool> heldGlobals(const std::vector<bool>& fixed, const Eigen::VectorXd& theta, const Eigen::VectorXd& lower,
                              const Eigen::VectorXd& upper, const Eigen::VectorXd& a_g) {
  std::vector<bool> held = fixed;
  for (int i = 0; i < static_cast<int>(held.size()); ++i)
    held[i] = held[i] || (theta(i) <= lower(i) && a_g(i) > 0.0) || (theta(i) >= upper(i) && a_g(i) < 0.0);
  return held;
}

/// |theta_i - from_i| <= tol (|from_i| + tol) for every global.
bool smallStep(const Eigen::VectorXd& theta, const Eigen::VectorXd& from, double tol) {
  bool small_step = true;
  for (int i = 0; i < theta.size(); ++i)
    small_step = small_step && std::abs(theta(i) - from(i)) <= tol * (std::abs(from(i)) + tol);
  return small_step;
}

/// One Levenberg-Marquardt step from `out`: the damping raised until a step lowers the cost,
/// which is then taken (and the damping lowered). False when no step does below the largest
/// damping; `converged` when the step taken is within the tolerances.
bool takeDampedStep(const NormalEquations& ne, const std::vector<bool>& held, const Eigen::VectorXd& lower,
                    const Eigen::VectorXd& upper, const BlockLmSettings& settings, BlockCost& total, double& lambda,
                    BlockLmResult& out, bool& converged) {
  while (lambda < 1e12) {
    Eigen::VectorXd d_theta;
    std::vector<Eigen::VectorXd> d_local;
    if (!solveStep(ne, lambda, held, d_theta, d_local)) {
      lambda *= 4.0;
      continue;
    }
    const Eigen::VectorXd theta = (out.theta + d_theta).cwiseMax(lower).cwiseMin(upper);
    std::vector<Eigen::VectorXd> locals = out.locals;
    for (std::size_t w = 0; w < d_local.size(); ++w) locals[w] += d_local[w];
    const double cost = total(theta, locals);
    if (!(cost < out.cost)) {
      lambda *= 4.0;
      continue;
    }
    const double decrease = (out.cost - cost) / std::max(out.cost, 1e-300);
    const bool small_step = smallStep(theta, out.theta, settings.relative_step_tolerance);
    out.theta = theta;
    out.locals = std::move(locals);
    out.cost = cost;
    lambda = std::max(lambda / 3.0, 1e-12);
    converged = decrease < settings.relative_cost_tolerance || small_step;
    return true;
  }
  return false;
}

}  // namespace

BlockLmResult solveBlockLeastSquares(const BlockResiduals& f, const Eigen::VectorXd& theta0,
                                     const std::vector<Eigen::VectorXd>& locals0, const Eigen::VectorXd& lower,
                                     const Eigen::VectorXd& upper, const BlockLmSettings& settings) {
  BlockLmResult out;
  const int ng = f.globals(), nb = f.blocks();
  out.theta = theta0.cwiseMax(lower).cwiseMin(upper);
  out.locals = locals0;
  std::vector<bool> fixed(ng);
  int n_locals = 0;
  for (int i = 0; i < ng; ++i) {
    fixed[i] = !(lower(i) < upper(i));
    if (!fixed[i]) ++out.free_globals;
  }
  for (int w = 0; w < nb; ++w) {
    out.residuals += f.residuals(w);
    n_locals += f.locals(w);
  }
  if (nb == 0 || out.residuals <= out.free_globals + n_locals) {
    out.status = LmStatus::kTooFewResiduals;
    return out;
  }

  std::vector<BlockLinearisation> lin(nb);
  BlockCost total(f, settings.threads);
  out.cost = total(out.theta, out.locals);
  if (!std::isfinite(out.cost)) return out;

  double lambda = settings.initial_damping;
  out.status = LmStatus::kMaxIterations;
  for (out.iterations = 0; out.iterations < settings.max_iterations; ++out.iterations) {
    if (!lineariseBlocks(f, out.theta, out.locals, false, settings.threads, lin)) {
      out.status = LmStatus::kNonFinite;
      return out;
    }
    const NormalEquations ne = assemble(lin, ng);
    const std::vector<bool> held = heldGlobals(fixed, out.theta, lower, upper, ne.a_g);
    bool converged = false;
    const bool accepted = takeDampedStep(ne, held, lower, upper, settings, total, lambda, out, converged);
    if (!accepted || converged) {  // no step lowers the cost any more: a minimum to this precision
      out.status = LmStatus::kConverged;
      ++out.iterations;
      break;
    }
  }
  if (!lineariseBlocks(f, out.theta, out.locals, true, settings.threads, lin)) {
    out.status = LmStatus::kNonFinite;
    return out;
  }
  covariances(lin, fixed, out.cost, out.residuals, n_locals, out);
  return out;
}

}  // namespace codrive::identify
