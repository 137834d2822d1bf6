// Checks of the QP data and loading of its inequality rows into the interior-point workspace.
#include <algorithm>
#include <cmath>

#include "solver/qp/riccati_qp_solver.hpp"

namespace codrive::solver {
namespace {

// The checks run on every QP, over some 20,000 numbers of the MPC's: each is one sum that is 0
// exactly when every entry passes (and NaN or nonzero otherwise), in four chains that the
// compiler vectorises (a single floating-point chain it would not reorder). Eigen's allFinite()
// costs several times more on these small blocks.
template <class F>
bool sumIsZero(const double* x, Eigen::Index n, F f) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  Eigen::Index i = 0;
  for (; i + 3 < n; i += 4) {
    s0 += f(x[i]);
    s1 += f(x[i + 1]);
    s2 += f(x[i + 2]);
    s3 += f(x[i + 3]);
  }
  for (; i < n; ++i) s0 += f(x[i]);
  return (s0 + s1) + (s2 + s3) == 0.0;
}
/// 0 x is 0 for a finite x, NaN for an infinite or NaN one.
bool allFinite(const double* x, Eigen::Index n) { return sumIsZero(x, n, [](double v) { return 0.0 * v; }); }
/// x - |x| is 0 for a finite x >= 0, negative below 0, NaN for +inf or NaN.
bool allFiniteNonNegative(const double* x, Eigen::Index n) {
  return sumIsZero(x, n, [](double v) { return v - std::abs(v); });
}

template <class M>
bool finiteOfSize(const M& m, Eigen::Index rows, Eigen::Index cols) {
  return m.rows() == rows && m.cols() == cols && allFinite(m.data(), m.size());
}

/// Bounds may be infinite, not NaN.
bool boundOfSize(const Eigen::VectorXd& v, Eigen::Index n) {
  if (v.size() != n) return false;
  for (Eigen::Index i = 0; i < n; ++i)
    if (v[i] != v[i]) return false;
  return true;
}

bool penaltyOfSize(const SoftPenalty& p, Eigen::Index n) {
  for (const Eigen::VectorXd* v : {&p.lin_lower, &p.lin_upper, &p.quad_lower, &p.quad_upper})
    if (v->size() != n || !allFiniteNonNegative(v->data(), n)) return false;
  return true;
}

template <class V>
bool sameSize(const V& v, int n) { return v.size() == static_cast<std::size_t>(n); }

}  // namespace

bool RiccatiQpSolver::checkData(const OcpQp& qp) {
  const OcpQpDims& d = qp.dims;
  const int N = dims_.N;
  if (d.N != N || d.nx != dims_.nx || d.nu != dims_.nu || d.ng != dims_.ng ||
      d.fixed_initial_state != dims_.fixed_initial_state)
    return false;
  if (!sameSize(qp.A, N) || !sameSize(qp.B, N) || !sameSize(qp.b, N)) return false;
  for (const auto* v : {&qp.Q, &qp.R, &qp.S, &qp.C, &qp.D})
    if (!sameSize(*v, N + 1)) return false;
  for (const auto* v : {&qp.q, &qp.r, &qp.lbx, &qp.ubx, &qp.lbu, &qp.ubu, &qp.lg, &qp.ug})
    if (!sameSize(*v, N + 1)) return false;
  for (const auto* v : {&qp.soft_x, &qp.soft_u, &qp.soft_g})
    if (!sameSize(*v, N + 1)) return false;
  if (!finiteOfSize(qp.x0, dims_.nx[0], 1)) return false;
  for (int k = 0; k <= N; ++k) {
    const int nx = dims_.nx[k], nu = dims_.nu[k], ng = dims_.ng[k];
    if (k < N) {
      const int nx1 = dims_.nx[k + 1];
      if (!finiteOfSize(qp.A[k], nx1, nx) || !finiteOfSize(qp.B[k], nx1, nu) ||
          !finiteOfSize(qp.b[k], nx1, 1))
        return false;
    }
    if (!finiteOfSize(qp.Q[k], nx, nx) || !finiteOfSize(qp.R[k], nu, nu) ||
        !finiteOfSize(qp.S[k], nu, nx) || !finiteOfSize(qp.q[k], nx, 1) ||
        !finiteOfSize(qp.r[k], nu, 1) || !finiteOfSize(qp.C[k], ng, nx) ||
        !finiteOfSize(qp.D[k], ng, nu))
      return false;
    if (!boundOfSize(qp.lbx[k], nx) || !boundOfSize(qp.ubx[k], nx) || !boundOfSize(qp.lbu[k], nu) ||
        !boundOfSize(qp.ubu[k], nu) || !boundOfSize(qp.lg[k], ng) || !boundOfSize(qp.ug[k], ng))
      return false;
    if (!penaltyOfSize(qp.soft_x[k], nx) || !penaltyOfSize(qp.soft_u[k], nu) ||
        !penaltyOfSize(qp.soft_g[k], ng))
      return false;
  }
  return true;
}

bool RiccatiQpSolver::loadRows(const OcpQp& qp) {
  const double big = settings_.infinity;
  pairs_ = 0;
  scale_ineq_ = 1.0;
  scale_stat_ = 1.0;
  scale_eq_ = 1.0 + qp.x0.lpNorm<Eigen::Infinity>();
  bool consistent = true;
  for (int k = 0; k <= dims_.N; ++k) {
    StageRows& w = rows_[k];
    const int nu = dims_.nu[k], nx = dims_.nx[k];
    const bool x_fixed = (k == 0 && dims_.fixed_initial_state);
    // The rows' bounds and penalties in one sweep, then the sides in two (hard, then soft).
    const auto check = [&](const Eigen::VectorXd& lb, const Eigen::VectorXd& ub, const SoftPenalty& soft,
                           bool enabled) {
      for (int i = 0; enabled && i < lb.size(); ++i) {
        const double lo = lb[i], up = ub[i];
        // A lower bound of +inf (upper of -inf) cannot be met, however soft.
        if (lo >= big || up <= -big) consistent = false;
        const bool on_lo = std::abs(lo) < big, on_up = std::abs(up) < big;
        const bool soft_lo = on_lo && (soft.lin_lower[i] > 0.0 || soft.quad_lower[i] > 0.0);
        const bool soft_up = on_up && (soft.lin_upper[i] > 0.0 || soft.quad_upper[i] > 0.0);
        if (on_lo && on_up && !soft_lo && !soft_up && lo > up) consistent = false;
        if (on_lo) scale_ineq_ = std::max(scale_ineq_, 1.0 + std::abs(lo));
        if (on_up) scale_ineq_ = std::max(scale_ineq_, 1.0 + std::abs(up));
        if (soft_lo || soft_up)
          scale_stat_ = std::max(scale_stat_, 1.0 + std::max(soft.lin_lower[i], soft.lin_upper[i]));
      }
    };
    const auto add = [&](int offset, const Eigen::VectorXd& lb, const Eigen::VectorXd& ub, const SoftPenalty& soft,
                         bool enabled, bool soft_pass) {
      for (int i = 0; enabled && i < lb.size(); ++i) {
        for (const bool up : {false, true}) {
          const double bound = up ? ub[i] : lb[i];
          if (!(std::abs(bound) < big)) continue;
          const double z = up ? soft.lin_upper[i] : soft.lin_lower[i];
          const double zq = up ? soft.quad_upper[i] : soft.quad_lower[i];
          if ((z > 0.0 || zq > 0.0) != soft_pass) continue;
          const int n = w.n_sides++;
          w.row[n] = offset + i;
          w.upper[n] = up;
          w.sign[n] = up ? -1.0 : 1.0;
          w.d[n] = bound;
          w.z[n] = z;
          w.zq[n] = zq;
          pairs_ += soft_pass ? 2 : 1;
        }
      }
    };
    w.has_d = dims_.ng[k] > 0 && nu > 0 && !qp.D[k].isZero(0.0);
    check(qp.lbu[k], qp.ubu[k], qp.soft_u[k], true);
    check(qp.lbx[k], qp.ubx[k], qp.soft_x[k], !x_fixed);  // x_0 given: its box is moot
    check(qp.lg[k], qp.ug[k], qp.soft_g[k], true);
    w.n_sides = 0;
    for (const bool soft_pass : {false, true}) {
      add(0, qp.lbu[k], qp.ubu[k], qp.soft_u[k], true, soft_pass);
      add(nu, qp.lbx[k], qp.ubx[k], qp.soft_x[k], !x_fixed, soft_pass);
      add(nu + nx, qp.lg[k], qp.ug[k], qp.soft_g[k], true, soft_pass);
      if (!soft_pass) w.n_hard = w.n_sides;
    }
    if (!x_fixed) scale_stat_ = std::max(scale_stat_, 1.0 + qp.q[k].lpNorm<Eigen::Infinity>());
    scale_stat_ = std::max(scale_stat_, 1.0 + qp.r[k].lpNorm<Eigen::Infinity>());
    if (k < dims_.N) scale_eq_ = std::max(scale_eq_, 1.0 + qp.b[k].lpNorm<Eigen::Infinity>());
  }
  return consistent;
}

}  // namespace codrive::solver
