#include "solver/qp/ocp_qp.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace codrive::solver {
namespace {

SoftPenalty zeroPenalty(int rows) {
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(rows);
  return SoftPenalty{z, z, z, z};
}

double softCost(const SoftPenalty& p, const Eigen::VectorXd& s_lower, const Eigen::VectorXd& s_upper,
                int offset) {
  double f = 0.0;
  for (int i = 0; i < p.lin_lower.size(); ++i) {
    const double sl = s_lower[offset + i], su = s_upper[offset + i];
    f += p.lin_lower[i] * sl + 0.5 * p.quad_lower[i] * sl * sl;
    f += p.lin_upper[i] * su + 0.5 * p.quad_upper[i] * su * su;
  }
  return f;
}

}  // namespace

OcpQpDims OcpQpDims::uniform(int N, int nx, int nu, int ng, bool fixed_initial_state) {
  OcpQpDims d;
  d.N = N;
  d.nx.assign(N + 1, nx);
  d.nu.assign(N + 1, nu);
  d.nu[N] = 0;
  d.ng.assign(N + 1, ng);
  d.fixed_initial_state = fixed_initial_state;
  return d;
}

void OcpQpDims::check() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("OcpQpDims: " + what); };
  if (N < 1) fail("N must be >= 1, got " + std::to_string(N));
  const auto n = static_cast<std::size_t>(N + 1);
  if (nx.size() != n || nu.size() != n || ng.size() != n)
    fail("nx, nu, ng need N + 1 = " + std::to_string(N + 1) + " entries");
  for (int k = 0; k <= N; ++k)
    if (nx[k] < 0 || nu[k] < 0 || ng[k] < 0) fail("negative size at stage " + std::to_string(k));
}

OcpQp::OcpQp(const OcpQpDims& d) : dims(d) {
  dims.check();
  const int N = dims.N;
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < N; ++k) {
    A.push_back(Eigen::MatrixXd::Zero(dims.nx[k + 1], dims.nx[k]));
    B.push_back(Eigen::MatrixXd::Zero(dims.nx[k + 1], dims.nu[k]));
    b.push_back(Eigen::VectorXd::Zero(dims.nx[k + 1]));
  }
  for (int k = 0; k <= N; ++k) {
    const int nx = dims.nx[k], nu = dims.nu[k], ng = dims.ng[k];
    Q.push_back(Eigen::MatrixXd::Zero(nx, nx));
    R.push_back(Eigen::MatrixXd::Zero(nu, nu));
    S.push_back(Eigen::MatrixXd::Zero(nu, nx));
    q.push_back(Eigen::VectorXd::Zero(nx));
    r.push_back(Eigen::VectorXd::Zero(nu));
    lbx.push_back(Eigen::VectorXd::Constant(nx, -inf));
    ubx.push_back(Eigen::VectorXd::Constant(nx, inf));
    lbu.push_back(Eigen::VectorXd::Constant(nu, -inf));
    ubu.push_back(Eigen::VectorXd::Constant(nu, inf));
    C.push_back(Eigen::MatrixXd::Zero(ng, nx));
    D.push_back(Eigen::MatrixXd::Zero(ng, nu));
    lg.push_back(Eigen::VectorXd::Constant(ng, -inf));
    ug.push_back(Eigen::VectorXd::Constant(ng, inf));
    soft_x.push_back(zeroPenalty(nx));
    soft_u.push_back(zeroPenalty(nu));
    soft_g.push_back(zeroPenalty(ng));
  }
  x0 = Eigen::VectorXd::Zero(dims.nx[0]);
}

OcpQpSolution::OcpQpSolution(const OcpQpDims& dims) {
  dims.check();
  for (int k = 0; k <= dims.N; ++k) {
    x.push_back(Eigen::VectorXd::Zero(dims.nx[k]));
    u.push_back(Eigen::VectorXd::Zero(dims.nu[k]));
    if (k < dims.N) pi.push_back(Eigen::VectorXd::Zero(dims.nx[k + 1]));
    const Eigen::VectorXd rows = Eigen::VectorXd::Zero(dims.rows(k));
    lam_lower.push_back(rows);
    lam_upper.push_back(rows);
    slack_lower.push_back(rows);
    slack_upper.push_back(rows);
  }
}

double objective(const OcpQp& qp, const OcpQpSolution& sol) {
  double f = 0.0;
  for (int k = 0; k <= qp.dims.N; ++k) {
    const Eigen::VectorXd& x =
        (k == 0 && qp.dims.fixed_initial_state) ? qp.x0 : sol.x[static_cast<std::size_t>(k)];
    const Eigen::VectorXd& u = sol.u[k];
    f += 0.5 * x.dot(qp.Q[k] * x) + 0.5 * u.dot(qp.R[k] * u) + u.dot(qp.S[k] * x);
    f += qp.q[k].dot(x) + qp.r[k].dot(u);
    const int nu = qp.dims.nu[k], nx = qp.dims.nx[k];
    f += softCost(qp.soft_u[k], sol.slack_lower[k], sol.slack_upper[k], 0);
    f += softCost(qp.soft_x[k], sol.slack_lower[k], sol.slack_upper[k], nu);
    f += softCost(qp.soft_g[k], sol.slack_lower[k], sol.slack_upper[k], nu + nx);
  }
  return f;
}

}  // namespace codrive::solver
