#include "random_ocp_qp.hpp"

#include <limits>
#include <random>

namespace codrive::solver::test {

OcpQp randomOcpQp(const OcpQpDims& dims, const RandomQpOptions& o) {
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double inf = std::numeric_limits<double>::infinity();
  const auto randn = [&](int rows, int cols) {
    Eigen::MatrixXd m(rows, cols);
    for (int i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
    return m;
  };
  OcpQp qp(dims);
  const int N = dims.N;
  std::vector<Eigen::VectorXd> x(N + 1), u(N + 1);
  x[0] = randn(dims.nx[0], 1);
  qp.x0 = x[0];
  for (int k = 0; k <= N; ++k) {
    const int nx = dims.nx[k], nu = dims.nu[k], n = nx + nu;
    const Eigen::MatrixXd M = randn(n, n);
    const Eigen::MatrixXd H = M * M.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
    qp.Q[k] = H.topLeftCorner(nx, nx);
    qp.R[k] = H.bottomRightCorner(nu, nu);
    qp.S[k] = H.bottomLeftCorner(nu, nx);
    qp.q[k] = o.gradient_scale * randn(nx, 1);
    qp.r[k] = o.gradient_scale * randn(nu, 1);
    u[k] = 0.5 * randn(nu, 1);
    if (k < N) {
      const int nx1 = dims.nx[k + 1];
      qp.A[k] = o.dynamics_spread * randn(nx1, nx);
      for (int i = 0; i < std::min(nx, nx1); ++i) qp.A[k](i, i) += o.dynamics_diagonal;
      qp.B[k] = 0.5 * randn(nx1, nu);
      qp.b[k] = 0.1 * randn(nx1, 1);
      x[k + 1] = qp.A[k] * x[k] + qp.B[k] * u[k] + qp.b[k];
    }
  }
  // Bounds a random margin away from the simulated trajectory, some sides inactive or soft.
  const auto place = [&](const Eigen::VectorXd& nominal, Eigen::VectorXd& lb, Eigen::VectorXd& ub,
                         SoftPenalty& soft) {
    for (int i = 0; i < nominal.size(); ++i) {
      lb[i] = uniform(rng) < o.inactive_fraction ? -inf : nominal[i] - 0.2 - 0.8 * uniform(rng);
      ub[i] = uniform(rng) < o.inactive_fraction ? inf : nominal[i] + 0.2 + 0.8 * uniform(rng);
      if (uniform(rng) < o.soft_fraction) {
        soft.lin_lower[i] = 2.0 * uniform(rng);
        soft.quad_lower[i] = 0.5 + 5.0 * uniform(rng);
      }
      if (uniform(rng) < o.soft_fraction) {
        soft.lin_upper[i] = 2.0 * uniform(rng);
        soft.quad_upper[i] = uniform(rng) < 0.3 ? 0.0 : 0.5 + 5.0 * uniform(rng);
        if (soft.quad_upper[i] == 0.0) soft.lin_upper[i] += 0.5;  // pure L1 penalty
      }
    }
  };
  for (int k = 0; k <= N; ++k) {
    if (o.box_u) place(u[k], qp.lbu[k], qp.ubu[k], qp.soft_u[k]);
    if (o.box_x && !(k == 0 && dims.fixed_initial_state))
      place(x[k], qp.lbx[k], qp.ubx[k], qp.soft_x[k]);
    const int ng = dims.ng[k];
    if (ng > 0) {
      qp.C[k] = randn(ng, dims.nx[k]);
      qp.D[k] = randn(ng, dims.nu[k]);
      place(qp.C[k] * x[k] + qp.D[k] * u[k], qp.lg[k], qp.ug[k], qp.soft_g[k]);
    }
  }
  return qp;
}

}  // namespace codrive::solver::test
