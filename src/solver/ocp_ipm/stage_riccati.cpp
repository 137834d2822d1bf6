#include "solver/ocp_ipm/stage_riccati.hpp"

#include <cmath>

// The stage matrices are small (a few to a few tens of rows): coefficient-wise (lazy) products
// beat the blocked kernels Eigen picks for dynamic sizes.

namespace codrive::solver {
namespace {
/// The size of a block of two parts, dynamic when either part is.
constexpr int sumOfSizes(int a, int b) { return a == Eigen::Dynamic || b == Eigen::Dynamic ? Eigen::Dynamic : a + b; }

/// m (or v) seen with R x C (or R) rows known at compile time, Eigen::Dynamic where they are not.
template <int R, int C>
Eigen::Map<Eigen::Matrix<double, R, C>> view(Eigen::MatrixXd& m) {
  return Eigen::Map<Eigen::Matrix<double, R, C>>(m.data(), m.rows(), m.cols());
}
template <int R, int C>
Eigen::Map<const Eigen::Matrix<double, R, C>> view(const Eigen::MatrixXd& m) {
  return Eigen::Map<const Eigen::Matrix<double, R, C>>(m.data(), m.rows(), m.cols());
}
template <int R>
Eigen::Map<Eigen::Matrix<double, R, 1>> view(Eigen::VectorXd& v) {
  return Eigen::Map<Eigen::Matrix<double, R, 1>>(v.data(), v.size());
}
template <int R>
Eigen::Map<const Eigen::Matrix<double, R, 1>> view(const Eigen::VectorXd& v) {
  return Eigen::Map<const Eigen::Matrix<double, R, 1>>(v.data(), v.size());
}
}  // namespace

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

template <int NX, int NU, int NL>
bool StageRiccati::backwardSweep(int& negative) {
  // Views with the sizes known at compile time where they are (TRO's 7 states, 3 inputs and 7
  // closing multipliers: fixed-size products, 44 % fewer instructions than dynamic ones), over
  // the same storage.
  constexpr int NY = sumOfSizes(NX, NL), NZ = sumOfSizes(NX, NU);
  const int nx = nx_, nu = nu_, nl = nl_, ny = ny_;
  auto PB = view<NX, NU>(PB_);
  auto PA = view<NX, NX>(PA_);
  auto Quu = view<NU, NU>(Quu_);
  auto Qux = view<NU, NX>(Qux_);
  auto Qul = view<NU, NL>(Qul_);
  for (int k = N_ - 1; k >= 0; --k) {
    const auto Pn = view<NY, NY>(P_[k + 1]);
    const auto Pxx = Pn.template topLeftCorner<NX, NX>(nx, nx);
    const auto Pxl = Pn.template topRightCorner<NX, NL>(nx, nl);
    const auto Hk = view<NZ, NZ>(H[k]);
    const auto Ak = view<NX, NX>(A[k]);
    const auto Bk = view<NX, NU>(B[k]);
    PB.noalias() = Pxx.lazyProduct(Bk);
    PA.noalias() = Pxx.lazyProduct(Ak);
    Quu = Hk.template bottomRightCorner<NU, NU>(nu, nu);
    Quu.noalias() += Bk.transpose().lazyProduct(PB);
    Qux = Hk.template bottomLeftCorner<NU, NX>(nu, nx);
    Qux.noalias() += Bk.transpose().lazyProduct(PA);
    Qul.noalias() = Bk.transpose().lazyProduct(Pxl);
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
    const auto Kx = view<NU, NX>(Kx_[k]);
    const auto Kl = view<NU, NL>(Kl_[k]);
    auto P = view<NY, NY>(P_[k]);
    auto Pk_xx = P.template topLeftCorner<NX, NX>(nx, nx);
    Pk_xx = Hk.template topLeftCorner<NX, NX>(nx, nx);
    Pk_xx.noalias() += Ak.transpose().lazyProduct(PA);
    Pk_xx.noalias() += Qux.transpose().lazyProduct(Kx);
    if (nl > 0) {
      auto Pk_xl = P.template topRightCorner<NX, NL>(nx, nl);
      Pk_xl.noalias() = Ak.transpose().lazyProduct(Pxl);
      Pk_xl.noalias() += Qux.transpose().lazyProduct(Kl);
      auto Pk_ll = P.template bottomRightCorner<NL, NL>(nl, nl);
      Pk_ll = Pn.template bottomRightCorner<NL, NL>(nl, nl);
      Pk_ll.noalias() += Qul.transpose().lazyProduct(Kl);
      P.template bottomLeftCorner<NL, NX>(nl, nx) = P.template topRightCorner<NX, NL>(nx, nl).transpose();
    }
    // Keep P exactly symmetric (round-off would otherwise grow along a long horizon).
    for (int i = 0; i < ny; ++i)
      for (int j = 0; j < i; ++j) P(i, j) = P(j, i) = 0.5 * (P(i, j) + P(j, i));
  }
  return true;
}

bool StageRiccati::factor() {
  const int nx = nx_;
  int negative = 0;
  Eigen::MatrixXd& PN = P_[N_];
  PN.setZero();
  if (periodic_) {
    // V_N = lambda^T dx_N: the closing condition's multiplier term.
    PN.topRightCorner(nx, nl_).setIdentity();
    PN.bottomLeftCorner(nl_, nx).setIdentity();
  } else {
    PN = H_terminal;
  }
  constexpr int X = Eigen::Dynamic;
  const bool swept = troSizes() ? backwardSweep<7, 3, 7>(negative) : backwardSweep<X, X, X>(negative);
  if (!swept) return false;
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

template <int NX, int NU, int NL>
void StageRiccati::solveSweeps() {
  constexpr int NY = sumOfSizes(NX, NL);
  const int nx = nx_, nu = nu_, nl = nl_;
  auto gx = view<NX>(gx_), next = view<NX>(next_);
  auto gl = view<NL>(gl_);
  auto qu = view<NU>(qu_);
  Eigen::VectorXd& sN = s_[N_];
  sN.setZero();
  if (!periodic_) sN = h_terminal;
  for (int k = N_ - 1; k >= 0; --k) {
    const auto Pn = view<NY, NY>(P_[k + 1]);
    const auto sn = view<NY>(s_[k + 1]);
    const auto ck = view<NX>(c[k]);
    const auto Ak = view<NX, NX>(A[k]);
    const auto Bk = view<NX, NU>(B[k]);
    gx = sn.template segment<NX>(0, nx);
    gx.noalias() += Pn.template topLeftCorner<NX, NX>(nx, nx) * ck;
    if (nl > 0) {
      gl = sn.template segment<NL>(nx, nl);
      gl.noalias() += Pn.template bottomLeftCorner<NL, NX>(nl, nx) * ck;
    }
    qu = h[k].tail(nu);
    qu.noalias() += Bk.transpose() * gx;
    kff_[k] = qu_;
    ldlt_[k].solveInPlace(kff_[k]);
    kff_[k] *= -1.0;
    auto sk = view<NY>(s_[k]);
    auto sx = sk.template segment<NX>(0, nx);
    sx = h[k].head(nx);
    sx.noalias() += Ak.transpose() * gx;
    sx.noalias() += view<NU, NX>(Kx_[k]).transpose() * qu;
    if (nl > 0) {
      auto sl = sk.template segment<NL>(nx, nl);
      sl = gl;
      sl.noalias() += view<NU, NL>(Kl_[k]).transpose() * qu;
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
  const Eigen::Map<const Eigen::Matrix<double, NL, 1>> lambda(y0_.data() + nx, nl);
  pi[0].setZero();
  if (periodic_) pi[0] = lambda;
  next = y0_.head(nx);
  for (int k = 0; k < N_; ++k) {
    Eigen::Map<Eigen::Matrix<double, NX, 1>> dx(dz[k].data(), nx);
    Eigen::Map<Eigen::Matrix<double, NU, 1>> du(dz[k].data() + nx, nu);
    dx = next;
    du = view<NU>(kff_[k]);
    du.noalias() += view<NU, NX>(Kx_[k]) * next;
    if (nl > 0) du.noalias() += view<NU, NL>(Kl_[k]) * lambda;
    next = view<NX>(c[k]);
    next.noalias() += view<NX, NX>(A[k]) * dx;
    next.noalias() += view<NX, NU>(B[k]) * du;
    const auto Pn = view<NY, NY>(P_[k + 1]);
    auto pk = view<NX>(pi[k + 1]);
    pk = view<NY>(s_[k + 1]).template segment<NX>(0, nx);
    pk.noalias() += Pn.template topLeftCorner<NX, NX>(nx, nx) * next;
    if (nl > 0) pk.noalias() += Pn.template topRightCorner<NX, NL>(nx, nl) * lambda;
  }
  if (!periodic_) dx_terminal = next_;
}

void StageRiccati::solve() {
  constexpr int X = Eigen::Dynamic;
  if (troSizes()) solveSweeps<7, 3, 7>();
  else solveSweeps<X, X, X>();
}

}  // namespace codrive::solver
