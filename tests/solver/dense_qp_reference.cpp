#include "dense_qp_reference.hpp"

#include <cmath>
#include <limits>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

namespace codrive::solver::test {
namespace {

constexpr double kIpoptInf = 1e20;

// Growing dense QP: variables and constraint rows appended one by one.
class Builder {
 public:
  explicit Builder(int n_base) : n_(n_base), v_lo_(n_base, -kIpoptInf), v_up_(n_base, kIpoptInf),
                                 c_(n_base, 0.0), hdiag_extra_(n_base, 0.0) {}
  int addVariable(double lo, double up, double lin, double quad) {
    v_lo_.push_back(lo);
    v_up_.push_back(up);
    c_.push_back(lin);
    hdiag_extra_.push_back(quad);
    return n_++;
  }
  void addRow(std::vector<std::pair<int, double>> coeffs, Eigen::RowVectorXd dense_part,
              int dense_offset, double lo, double up) {
    rows_.push_back({std::move(coeffs), std::move(dense_part), dense_offset, lo, up});
  }
  void bound(int i, double lo, double up) {
    v_lo_[i] = std::max(v_lo_[i], lo);
    v_up_[i] = std::min(v_up_[i], up);
  }
  DenseQp finish(const Eigen::MatrixXd& H_base, const Eigen::VectorXd& c_base) const {
    DenseQp d;
    const int nb = static_cast<int>(H_base.rows());
    d.H = Eigen::MatrixXd::Zero(n_, n_);
    d.H.topLeftCorner(nb, nb) = H_base;
    d.c = Eigen::Map<const Eigen::VectorXd>(c_.data(), n_);
    d.c.head(nb) += c_base;
    for (int i = nb; i < n_; ++i) d.H(i, i) = hdiag_extra_[i];
    d.lv = Eigen::Map<const Eigen::VectorXd>(v_lo_.data(), n_);
    d.uv = Eigen::Map<const Eigen::VectorXd>(v_up_.data(), n_);
    const int m = static_cast<int>(rows_.size());
    d.J = Eigen::MatrixXd::Zero(m, n_);
    d.lc.resize(m);
    d.uc.resize(m);
    for (int i = 0; i < m; ++i) {
      const Row& r = rows_[i];
      d.J.row(i).segment(r.dense_offset, r.dense.size()) += r.dense;
      for (const auto& [j, a] : r.coeffs) d.J(i, j) += a;
      d.lc[i] = r.lo;
      d.uc[i] = r.up;
    }
    return d;
  }

 private:
  struct Row {
    std::vector<std::pair<int, double>> coeffs;
    Eigen::RowVectorXd dense;
    int dense_offset;
    double lo, up;
  };
  int n_;
  std::vector<double> v_lo_, v_up_, c_, hdiag_extra_;
  std::vector<Row> rows_;
};

bool isSoft(const SoftPenalty& p, int i, bool lower) {
  return lower ? (p.lin_lower[i] > 0 || p.quad_lower[i] > 0)
               : (p.lin_upper[i] > 0 || p.quad_upper[i] > 0);
}

// Rows g(v) = coeffs v with bounds [lb, ub]: hard sides as one row (or variable bounds when the
// row is a single variable), each soft side as its own row with a slack variable.
void addBounded(Builder& b, const Eigen::RowVectorXd& dense, int offset, int single_var,
                double lb, double ub, const SoftPenalty& p, int i) {
  const bool lo_on = !std::isinf(lb), up_on = !std::isinf(ub);
  const bool lo_soft = lo_on && isSoft(p, i, true), up_soft = up_on && isSoft(p, i, false);
  const double hard_lo = lo_on && !lo_soft ? lb : -kIpoptInf;
  const double hard_up = up_on && !up_soft ? ub : kIpoptInf;
  if (hard_lo > -kIpoptInf || hard_up < kIpoptInf) {
    if (single_var >= 0) b.bound(single_var, hard_lo, hard_up);
    else b.addRow({}, dense, offset, hard_lo, hard_up);
  }
  if (lo_soft) {  // g + s >= lb
    const int s = b.addVariable(0.0, kIpoptInf, p.lin_lower[i], p.quad_lower[i]);
    b.addRow({{s, 1.0}}, dense, offset, lb, kIpoptInf);
  }
  if (up_soft) {  // g - s <= ub
    const int s = b.addVariable(0.0, kIpoptInf, p.lin_upper[i], p.quad_upper[i]);
    b.addRow({{s, -1.0}}, dense, offset, -kIpoptInf, ub);
  }
}

class DenseQpNlp : public Ipopt::TNLP {
 public:
  explicit DenseQpNlp(const DenseQp& qp) : qp_(qp) {
    for (int i = 0; i < qp.J.rows(); ++i)
      for (int j = 0; j < qp.J.cols(); ++j)
        if (qp.J(i, j) != 0.0) jac_.push_back({i, j});
    for (int i = 0; i < qp.H.rows(); ++i)
      for (int j = 0; j <= i; ++j)
        if (qp.H(i, j) != 0.0) hess_.push_back({i, j});
  }
  Eigen::VectorXd solution;
  bool solved = false;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac,
                    Ipopt::Index& nnz_h, IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(qp_.H.rows());
    m = static_cast<Ipopt::Index>(qp_.J.rows());
    nnz_jac = static_cast<Ipopt::Index>(jac_.size());
    nnz_h = static_cast<Ipopt::Index>(hess_.size());
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    for (int i = 0; i < n; ++i) { xl[i] = qp_.lv[i]; xu[i] = qp_.uv[i]; }
    for (int i = 0; i < m; ++i) { gl[i] = qp_.lc[i]; gu[i] = qp_.uc[i]; }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    for (int i = 0; i < n; ++i) x[i] = 0.0;
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = qp_.objective(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, n) = qp_.H * Eigen::Map<const Eigen::VectorXd>(x, n) + qp_.c;
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, m) = qp_.J * Eigen::Map<const Eigen::VectorXd>(x, n);
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* irow, Ipopt::Index* jcol, Ipopt::Number* values) override {
    for (std::size_t e = 0; e < jac_.size(); ++e) {
      if (values == nullptr) { irow[e] = jac_[e].first; jcol[e] = jac_[e].second; }
      else values[e] = qp_.J(jac_[e].first, jac_[e].second);
    }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* irow, Ipopt::Index* jcol,
              Ipopt::Number* values) override {
    for (std::size_t e = 0; e < hess_.size(); ++e) {
      if (values == nullptr) { irow[e] = hess_[e].first; jcol[e] = hess_[e].second; }
      else values[e] = obj_factor * qp_.H(hess_[e].first, hess_[e].second);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solved = (status == Ipopt::SUCCESS);
    solution = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 private:
  const DenseQp& qp_;
  std::vector<std::pair<int, int>> jac_, hess_;
};

}  // namespace

DenseQp denseFromOcp(const OcpQp& qp) {
  const OcpQpDims& d = qp.dims;
  std::vector<int> xo(d.N + 1), uo(d.N + 1);
  int n = 0;
  for (int k = 0; k <= d.N; ++k) {
    xo[k] = n;
    n += d.nx[k];
    uo[k] = n;
    n += d.nu[k];
  }
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  Builder b(n);
  for (int k = 0; k <= d.N; ++k) {
    const int nx = d.nx[k], nu = d.nu[k];
    H.block(xo[k], xo[k], nx, nx) += qp.Q[k];
    H.block(uo[k], uo[k], nu, nu) += qp.R[k];
    H.block(uo[k], xo[k], nu, nx) += qp.S[k];
    H.block(xo[k], uo[k], nx, nu) += qp.S[k].transpose();
    c.segment(xo[k], nx) += qp.q[k];
    c.segment(uo[k], nu) += qp.r[k];
    if (k < d.N) {  // A x_k + B u_k - x_{k+1} = -b_k, one row per state
      for (int i = 0; i < d.nx[k + 1]; ++i) {
        Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(nx + nu);
        row << qp.A[k].row(i), qp.B[k].row(i);
        b.addRow({{xo[k + 1] + i, -1.0}}, row, xo[k], -qp.b[k][i], -qp.b[k][i]);
      }
    }
    const bool x_fixed = (k == 0 && d.fixed_initial_state);
    for (int i = 0; i < nx; ++i) {
      if (x_fixed) {
        b.bound(xo[k] + i, qp.x0[i], qp.x0[i]);
        continue;
      }
      Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(1);
      e[0] = 1.0;
      addBounded(b, e, xo[k] + i, xo[k] + i, qp.lbx[k][i], qp.ubx[k][i], qp.soft_x[k], i);
    }
    for (int i = 0; i < nu; ++i) {
      Eigen::RowVectorXd e = Eigen::RowVectorXd::Ones(1);
      addBounded(b, e, uo[k] + i, uo[k] + i, qp.lbu[k][i], qp.ubu[k][i], qp.soft_u[k], i);
    }
    for (int i = 0; i < d.ng[k]; ++i) {
      Eigen::RowVectorXd row(nx + nu);
      row << qp.C[k].row(i), qp.D[k].row(i);
      addBounded(b, row, xo[k], -1, qp.lg[k][i], qp.ug[k][i], qp.soft_g[k], i);
    }
  }
  DenseQp dense = b.finish(H, c);
  dense.x_offset = xo;
  dense.u_offset = uo;
  return dense;
}

DenseSolution solveWithIpopt(const OcpQp& qp) {
  const DenseQp dense = denseFromOcp(qp);
  Ipopt::SmartPtr<DenseQpNlp> nlp = new DenseQpNlp(dense);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetNumericValue("tol", 1e-11);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-11);
  app->Options()->SetNumericValue("dual_inf_tol", 1e-11);
  app->Options()->SetNumericValue("compl_inf_tol", 1e-11);
  app->Options()->SetIntegerValue("max_iter", 500);
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetStringValue("mehrotra_algorithm", "no");
  DenseSolution out;
  if (app->Initialize() != Ipopt::Solve_Succeeded) return out;
  app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  out.solved = nlp->solved;
  out.v = nlp->solution;
  if (out.v.size() != dense.H.rows()) return DenseSolution{};
  out.objective = dense.objective(out.v);
  for (int k = 0; k <= qp.dims.N; ++k) {
    out.x.push_back(out.v.segment(dense.x_offset[k], qp.dims.nx[k]));
    out.u.push_back(out.v.segment(dense.u_offset[k], qp.dims.nu[k]));
  }
  return out;
}

ActiveSetSolution solveOnActiveSet(const DenseQp& qp, const Eigen::VectorXd& guess,
                                   double active_tol) {
  const int n = static_cast<int>(qp.H.rows());
  // Active rows a^T v = beta with sign +1 (lower bound: multiplier >= 0 in H v + c = A^T y).
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> rhs, sign;
  const auto consider = [&](const Eigen::RowVectorXd& a, double value, double lo, double up) {
    if (lo == up) {
      rows.push_back(a); rhs.push_back(lo); sign.push_back(0.0);
    } else if (lo > -kIpoptInf && std::abs(value - lo) <= active_tol) {
      rows.push_back(a); rhs.push_back(lo); sign.push_back(1.0);
    } else if (up < kIpoptInf && std::abs(value - up) <= active_tol) {
      rows.push_back(a); rhs.push_back(up); sign.push_back(-1.0);
    }
  };
  for (int i = 0; i < n; ++i) {
    Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(n);
    e[i] = 1.0;
    consider(e, guess[i], qp.lv[i], qp.uv[i]);
  }
  const Eigen::VectorXd Jv = qp.J * guess;
  for (int i = 0; i < qp.J.rows(); ++i) consider(qp.J.row(i), Jv[i], qp.lc[i], qp.uc[i]);

  const int m = static_cast<int>(rows.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  Eigen::VectorXd b(n + m);
  K.topLeftCorner(n, n) = qp.H;
  b.head(n) = -qp.c;
  for (int i = 0; i < m; ++i) {
    K.block(n + i, 0, 1, n) = rows[i];
    K.block(0, n + i, n, 1) = -rows[i].transpose();
    b[n + i] = rhs[i];
  }
  // H v - A^T y = -c, A v = beta. Partial pivoting first (full pivoting costs ~20 s at MPC
  // sizes); full pivoting when that fails, e.g. degenerate active rows make K singular.
  const auto evaluate = [&](const Eigen::VectorXd& sol) {
    ActiveSetSolution out;
    out.v = sol.head(n);
    out.objective = qp.objective(out.v);
    out.active = m;
    const Eigen::VectorXd Jw = qp.J * out.v;
    for (int i = 0; i < n; ++i)
      out.max_violation = std::max({out.max_violation, qp.lv[i] - out.v[i], out.v[i] - qp.uv[i]});
    for (int i = 0; i < qp.J.rows(); ++i)
      out.max_violation = std::max({out.max_violation, qp.lc[i] - Jw[i], Jw[i] - qp.uc[i]});
    for (int i = 0; i < m; ++i)
      if (sign[i] != 0.0) out.min_multiplier = std::min(out.min_multiplier, sign[i] * sol[n + i]);
    const double kkt = (K * sol - b).lpNorm<Eigen::Infinity>();
    out.valid = kkt < 1e-9 && out.max_violation < 1e-9 && out.min_multiplier > -1e-9;
    return out;
  };
  const ActiveSetSolution fast = evaluate(K.partialPivLu().solve(b));
  return fast.valid ? fast : evaluate(K.fullPivLu().solve(b));
}

DenseSolution referenceSolution(const OcpQp& qp) {
  DenseSolution ref = solveWithIpopt(qp);
  if (!ref.solved) return ref;
  const DenseQp dense = denseFromOcp(qp);
  const ActiveSetSolution exact = solveOnActiveSet(dense, ref.v, 1e-6);
  if (!exact.valid) {
    ref.solved = false;
    return ref;
  }
  ref.v = exact.v;
  ref.objective = exact.objective;
  for (int k = 0; k <= qp.dims.N; ++k) {
    ref.x[k] = ref.v.segment(dense.x_offset[k], qp.dims.nx[k]);
    ref.u[k] = ref.v.segment(dense.u_offset[k], qp.dims.nu[k]);
  }
  return ref;
}

}  // namespace codrive::solver::test
