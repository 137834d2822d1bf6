#include "solver/ocp_ipm/stage_riccati.hpp"

#include <cmath>

// The stage matrices are small (a few to a few tens of rows): coefficient-wise (lazy) products
// beat the blocked kernels Eigen picks for dynamic sizes.

namespace codrive::solver {

StageRiccati::StageRiccati(int stages, int nx, int nu, bool periodic)
    : N_(stages), nx_(nx), nu_(nu), nl_(periodic ? nx : 0), ny_(nx + (periodic ? nx : 0)), periodic_(periodic),
      closing_eig_(periodic ? 2 * nx : 1), first_llt_(nx) {
  const int nz = nx + nu;
  H.assign(N_, Eigen::MatrixXd::Zero(nz, nz));
  h.assign(N_, Eigen::VectorXd::Zero(nz));
  A.assign(N_, Eigen::MatrixXd::Zero(nx, nx));
  B.assign(N_, Eigen::MatrixXd::Zero(nx, nu));
  c.assign(N_, Eigen::VectorXd::Zero(nx));
  H_terminal = Eigen::MatrixXd::Zero(nx, nx);
  h_terminal = Eigen::VectorXd::Zero(nx);
  dz.assign(N_, Eigen::VectorXd::Zero(nz));
  dx_terminal = Eigen::VectorXd::Zero(nx);
  pi.assign(N_ + 1, Eigen::VectorXd::Zero(nx));
  P_.assign(N_ + 1, Eigen::MatrixXd::Zero(ny_, ny_));
  s_.assign(N_ + 1, Eigen::VectorXd::Zero(ny_));
  Kx_.assign(N_, Eigen::MatrixXd::Zero(nu, nx));
  Kl_.assign(N_, Eigen::MatrixXd::Zero(nu, nl_));
  kff_.assign(N_, Eigen::VectorXd::Zero(nu));
  // built in place: a copy of an unfactorised LDLT reads its uninitialised status (UBSan)
  ldlt_.clear();
  ldlt_.reserve(N_);
  for (int k = 0; k < N_; ++k) ldlt_.emplace_back(nu);
  PB_.resize(nx, nu);
  PA_.resize(nx, nx);
  Qux_.resize(nu, nx);
  Qul_.resize(nu, nl_);
  Quu_.resize(nu, nu);
  closing_.resize(ny_, ny_);
  gx_.resize(nx);
  gl_.resize(nl_);
  qu_.resize(nu);
  y0_.resize(ny_);
  tmp_ny_.resize(ny_);
  next_.resize(nx);
  h_save_ = dz_save_ = h;
  c_save_ = c;
  pi_save_ = pi;
  hN_save_ = dxN_save_ = h_terminal;
}

double StageRiccati::residual(const std::vector<Eigen::VectorXd>& hh, const std::vector<Eigen::VectorXd>& cc,
                              const Eigen::VectorXd& hN) {
  // Writes the residual of K [dz; pi] + [h; c] into h (stationarity) and c (dynamics).
  const int nx = nx_;
  double r = 0.0;
  for (int k = 0; k < N_; ++k) {
    Eigen::VectorXd& rz = h[k];
    rz = hh[k];
    rz.noalias() += H[k] * dz[k];
    rz.head(nx).noalias() += A[k].transpose() * pi[k + 1];
    rz.tail(nu_).noalias() += B[k].transpose() * pi[k + 1];
    rz.head(nx) -= pi[k];
    Eigen::VectorXd& rc = c[k];
    rc = cc[k];
    rc.noalias() += A[k] * dz[k].head(nx);
    rc.noalias() += B[k] * dz[k].tail(nu_);
    if (k + 1 < N_) rc -= dz[k + 1].head(nx);
    else if (periodic_) rc -= dz[0].head(nx);
    else rc -= dx_terminal;
    r = std::max({r, rz.cwiseAbs().maxCoeff(), rc.cwiseAbs().maxCoeff()});
  }
  if (!periodic_) {
    h_terminal = hN;
    h_terminal.noalias() += H_terminal * dx_terminal;
    h_terminal -= pi[N_];
    r = std::max(r, h_terminal.cwiseAbs().maxCoeff());
  }
  return r;
}

double StageRiccati::solveRefined(int max_refinements) {
  solve();
  double scale = periodic_ ? 0.0 : h_terminal.cwiseAbs().maxCoeff();
  for (int k = 0; k < N_; ++k) {
    h_save_[k] = h[k];
    c_save_[k] = c[k];
    scale = std::max({scale, h[k].cwiseAbs().maxCoeff(), c[k].cwiseAbs().maxCoeff()});
  }
  hN_save_ = h_terminal;
  scale = std::max(scale, 1e-300);
  double rel = residual(h_save_, c_save_, hN_save_) / scale;
  for (int it = 0; it < max_refinements && rel > 1e-12; ++it) {
    for (int k = 0; k < N_; ++k) dz_save_[k] = dz[k];
    for (int k = 0; k <= N_; ++k) pi_save_[k] = pi[k];
    dxN_save_ = dx_terminal;
    solve();  // the correction, for the residual now in h, c
    for (int k = 0; k < N_; ++k) dz[k] += dz_save_[k];
    for (int k = 0; k <= N_; ++k) pi[k] += pi_save_[k];
    dx_terminal += dxN_save_;
    rel = residual(h_save_, c_save_, hN_save_) / scale;
  }
  // Leave the inputs as they were given.
  for (int k = 0; k < N_; ++k) {
    h[k] = h_save_[k];
    c[k] = c_save_[k];
  }
  h_terminal = hN_save_;
  return rel;
}

bool StageRiccati::factor() {
  const int nx = nx_, nu = nu_, nl = nl_;
  int negative = 0;
  Eigen::MatrixXd& PN = P_[N_];
  PN.setZero();
  if (periodic_) {
    // V_N = lambda^T dx_N: the closing condition's multiplier term.
    PN.topRightCorner(nx, nl).setIdentity();
    PN.bottomLeftCorner(nl, nx).setIdentity();
  } else {
    PN = H_terminal;
  }
  for (int k = N_ - 1; k >= 0; --k) {
    const Eigen::MatrixXd& Pn = P_[k + 1];
    const auto Pxx = Pn.topLeftCorner(nx, nx);
    const auto Pxl = Pn.topRightCorner(nx, nl);
    const Eigen::MatrixXd& Hk = H[k];
    PB_.noalias() = Pxx.lazyProduct(B[k]);
    PA_.noalias() = Pxx.lazyProduct(A[k]);
    Quu_ = Hk.bottomRightCorner(nu, nu);
    Quu_.noalias() += B[k].transpose().lazyProduct(PB_);
    Qux_ = Hk.bottomLeftCorner(nu, nx);
    Qux_.noalias() += B[k].transpose().lazyProduct(PA_);
    Qul_.noalias() = B[k].transpose().lazyProduct(Pxl);
    ldlt_[k].compute(Quu_);
    failed_stage_ = k;
    if (ldlt_[k].info() != Eigen::Success) return false;
    const auto& D = ldlt_[k].vectorD();
    const double scale = 1.0 + Quu_.diagonal().cwiseAbs().maxCoeff();
    for (int i = 0; i < nu; ++i) {
      if (!(std::abs(D(i)) > 1e-12 * scale)) return false;  // singular: the step would be huge
      if (D(i) < 0.0 && ++negative > nl) return false;       // more than the closing can make up
    }
    Kx_[k] = Qux_;
    ldlt_[k].solveInPlace(Kx_[k]);
    Kx_[k] *= -1.0;
    Kl_[k] = Qul_;
    if (nl > 0) {
      ldlt_[k].solveInPlace(Kl_[k]);
      Kl_[k] *= -1.0;
    }
    Eigen::MatrixXd& P = P_[k];
    auto Pk_xx = P.topLeftCorner(nx, nx);
    Pk_xx = Hk.topLeftCorner(nx, nx);
    Pk_xx.noalias() += A[k].transpose().lazyProduct(PA_);
    Pk_xx.noalias() += Qux_.transpose().lazyProduct(Kx_[k]);
    if (nl > 0) {
      auto Pk_xl = P.topRightCorner(nx, nl);
      Pk_xl.noalias() = A[k].transpose().lazyProduct(Pxl);
      Pk_xl.noalias() += Qux_.transpose().lazyProduct(Kl_[k]);
      auto Pk_ll = P.bottomRightCorner(nl, nl);
      Pk_ll = Pn.bottomRightCorner(nl, nl);
      Pk_ll.noalias() += Qul_.transpose().lazyProduct(Kl_[k]);
      P.bottomLeftCorner(nl, nx) = P.topRightCorner(nx, nl).transpose();
    }
    // Keep P exactly symmetric (round-off would otherwise grow along a long horizon).
    for (int i = 0; i < ny_; ++i)
      for (int j = 0; j < i; ++j) P(i, j) = P(j, i) = 0.5 * (P(i, j) + P(j, i));
  }
  failed_stage_ = N_;
  if (periodic_) {
    closing_ = P_[0];
    for (int i = 0; i < nx; ++i) {
      closing_(i, nx + i) -= 1.0;  // the closing term -lambda^T dx_0
      closing_(nx + i, i) -= 1.0;
    }
    closing_eig_.compute(closing_);
    if (closing_eig_.info() != Eigen::Success) return false;
    const auto& ev = closing_eig_.eigenvalues();
    const double scale = ev.cwiseAbs().maxCoeff();
    for (int i = 0; i < ny_; ++i) {
      if (!(std::abs(ev(i)) > 1e-14 * scale)) return false;
      if (ev(i) < 0.0) ++negative;
    }
    if (negative != nx) return false;
    failed_stage_ = -1;
    return true;
  }
  first_llt_.compute(P_[0]);
  if (first_llt_.info() != Eigen::Success) return false;
  failed_stage_ = -1;
  return true;
}

void StageRiccati::solve() {
  const int nx = nx_, nu = nu_, nl = nl_;
  Eigen::VectorXd& sN = s_[N_];
  sN.setZero();
  if (!periodic_) sN = h_terminal;
  for (int k = N_ - 1; k >= 0; --k) {
    const Eigen::MatrixXd& Pn = P_[k + 1];
    const Eigen::VectorXd& sn = s_[k + 1];
    gx_ = sn.head(nx);
    gx_.noalias() += Pn.topLeftCorner(nx, nx) * c[k];
    if (nl > 0) {
      gl_ = sn.tail(nl);
      gl_.noalias() += Pn.bottomLeftCorner(nl, nx) * c[k];
    }
    qu_ = h[k].tail(nu);
    qu_.noalias() += B[k].transpose() * gx_;
    kff_[k] = qu_;
    ldlt_[k].solveInPlace(kff_[k]);
    kff_[k] *= -1.0;
    Eigen::VectorXd& s = s_[k];
    auto sx = s.head(nx);
    sx = h[k].head(nx);
    sx.noalias() += A[k].transpose() * gx_;
    sx.noalias() += Kx_[k].transpose() * qu_;
    if (nl > 0) {
      auto sl = s.tail(nl);
      sl = gl_;
      sl.noalias() += Kl_[k].transpose() * qu_;
    }
  }
  if (periodic_) {
    // y0 = -closing^{-1} s_0 through the eigen-decomposition.
    tmp_ny_.noalias() = closing_eig_.eigenvectors().transpose() * s_[0];
    tmp_ny_.array() /= -closing_eig_.eigenvalues().array();
    y0_.noalias() = closing_eig_.eigenvectors() * tmp_ny_;
  } else {
    y0_ = -s_[0];
    first_llt_.solveInPlace(y0_);
  }
  const auto lambda = y0_.tail(nl);
  pi[0].setZero();
  if (periodic_) pi[0] = lambda;
  next_ = y0_.head(nx);
  for (int k = 0; k < N_; ++k) {
    Eigen::VectorXd& d = dz[k];
    d.head(nx) = next_;
    auto du = d.tail(nu);
    du = kff_[k];
    du.noalias() += Kx_[k] * next_;
    if (nl > 0) du.noalias() += Kl_[k] * lambda;
    next_ = c[k];
    next_.noalias() += A[k] * d.head(nx);
    next_.noalias() += B[k] * du;
    const Eigen::MatrixXd& Pn = P_[k + 1];
    pi[k + 1] = s_[k + 1].head(nx);
    pi[k + 1].noalias() += Pn.topLeftCorner(nx, nx) * next_;
    if (nl > 0) pi[k + 1].noalias() += Pn.topRightCorner(nx, nl) * lambda;
  }
  if (!periodic_) dx_terminal = next_;
}

}  // namespace codrive::solver
