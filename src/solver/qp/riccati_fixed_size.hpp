#pragma once
// The Riccati recursion of riccati_recursion.cpp with the stage sizes known at compile time
// (NX states, NU inputs, a fixed initial state): Eigen then unrolls and vectorises the small
// products that dominate the factorisation. Same algorithm, same storage (the dynamic-size
// members of RiccatiRecursion, viewed through fixed-size maps), so either path can serve.
#include <vector>

#include <Eigen/Dense>

namespace codrive::solver::riccati_fixed {

template <int NX, int NU>
struct Sizes {
  using MatXX = Eigen::Matrix<double, NX, NX>;
  using MatXU = Eigen::Matrix<double, NX, NU>;
  using MatUX = Eigen::Matrix<double, NU, NX>;
  using MatUU = Eigen::Matrix<double, NU, NU>;
  using VecX = Eigen::Matrix<double, NX, 1>;
  using VecU = Eigen::Matrix<double, NU, 1>;
  template <class M>
  using CMap = Eigen::Map<const M>;
  template <class M>
  using Map = Eigen::Map<M>;
};

/// Cost-to-go condensation of stage k < N onto P_{k+1}: the pivot block Re = R + B^T P B (to be
/// factorised by the caller), Lt = S + B^T P A and Pk = Q + A^T P A, each exactly symmetric where
/// it should be.
template <int NX, int NU>
void condenseStage(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                   const Eigen::MatrixXd& R, const Eigen::MatrixXd& S, const Eigen::MatrixXd& P_next,
                   Eigen::MatrixXd& Re, Eigen::MatrixXd& Lt, Eigen::MatrixXd& P) {
  using Z = Sizes<NX, NU>;
  const typename Z::template CMap<typename Z::MatXX> a(A.data()), q(Q.data()), p1(P_next.data());
  const typename Z::template CMap<typename Z::MatXU> b(B.data());
  const typename Z::template CMap<typename Z::MatUU> r(R.data());
  const typename Z::template CMap<typename Z::MatUX> s(S.data());
  const typename Z::MatXX pa = p1.lazyProduct(a);
  const typename Z::MatXU pb = p1.lazyProduct(b);
  // Symmetric results: the lower triangle only, mirrored (half the products of a full one).
  typename Z::template Map<typename Z::MatUU> re(Re.data());
  typename Z::template Map<typename Z::MatXX> pk(P.data());
  for (int j = 0; j < NU; ++j)
    for (int i = j; i < NU; ++i) re(i, j) = re(j, i) = 0.5 * (r(i, j) + r(j, i)) + b.col(i).dot(pb.col(j));
  for (int j = 0; j < NX; ++j)
    for (int i = j; i < NX; ++i) pk(i, j) = pk(j, i) = 0.5 * (q(i, j) + q(j, i)) + a.col(i).dot(pa.col(j));
  typename Z::template Map<typename Z::MatUX>(Lt.data()).noalias() = s + b.transpose().lazyProduct(pa);
}

/// Lt = L^{-1} Lt and P -= Lt^T Lt (symmetrised) after the pivot block's Cholesky factor L.
template <int NX, int NU>
void finishStage(const Eigen::MatrixXd& L, Eigen::MatrixXd& Lt, Eigen::MatrixXd* P) {
  using Z = Sizes<NX, NU>;
  const typename Z::template CMap<typename Z::MatUU> l(L.data());
  typename Z::template Map<typename Z::MatUX> lt(Lt.data());
  for (int j = 0; j < NX; ++j)  // forward substitution, column by column (no blocked solver)
    for (int i = 0; i < NU; ++i) {
      double v = lt(i, j);
      for (int m = 0; m < i; ++m) v -= l(i, m) * lt(m, j);
      lt(i, j) = v / l(i, i);
    }
  if (!P) return;
  typename Z::template Map<typename Z::MatXX> p(P->data());
  for (int j = 0; j < NX; ++j)
    for (int i = j; i < NX; ++i) p(i, j) = p(j, i) = p(i, j) - lt.col(i).dot(lt.col(j));
}

/// Backward and forward sweeps of RiccatiRecursion::solve for a fixed initial state.
template <int NX, int NU>
void solve(int N, const std::vector<Eigen::MatrixXd>& A, const std::vector<Eigen::MatrixXd>& B,
           const std::vector<Eigen::VectorXd>& q, const std::vector<Eigen::VectorXd>& r,
           const std::vector<Eigen::VectorXd>& b, const std::vector<Eigen::MatrixXd>& P,
           const std::vector<Eigen::MatrixXd>& L, const std::vector<Eigen::MatrixXd>& Lt,
           std::vector<Eigen::VectorXd>& p_vec, std::vector<Eigen::VectorXd>& l_vec,
           std::vector<Eigen::VectorXd>& dx, std::vector<Eigen::VectorXd>& du,
           std::vector<Eigen::VectorXd>& dpi) {
  using Z = Sizes<NX, NU>;
  using CX = typename Z::template CMap<typename Z::VecX>;
  using MX = typename Z::template Map<typename Z::VecX>;
  using MU = typename Z::template Map<typename Z::VecU>;
  using CMatXX = typename Z::template CMap<typename Z::MatXX>;
  using CMatXU = typename Z::template CMap<typename Z::MatXU>;
  using CMatUX = typename Z::template CMap<typename Z::MatUX>;
  using CMatUU = typename Z::template CMap<typename Z::MatUU>;
  // Backward: p_k = q_k + A^T v - Lt^T l, l = L^{-1} (r_k + B^T v), v = p_{k+1} + P_{k+1} b_k;
  // the terminal stage has no input.
  MX(p_vec[N].data()) = CX(q[N].data());
  for (int k = N - 1; k >= 0; --k) {
    const typename Z::VecX v = CX(p_vec[k + 1].data()) + CMatXX(P[k + 1].data()) * CX(b[k].data());
    MU l(l_vec[k].data());
    l = typename Z::template CMap<typename Z::VecU>(r[k].data()) + CMatXU(B[k].data()).transpose() * v;
    CMatUU(L[k].data()).template triangularView<Eigen::Lower>().solveInPlace(l);
    if (k == 0) break;  // x_0 is fixed: p_0 is not needed
    MX(p_vec[k].data()) = CX(q[k].data()) + CMatXX(A[k].data()).transpose() * v - CMatUX(Lt[k].data()).transpose() * l;
  }
  // Forward: u_k = -L^{-T} (Lt x_k + l), x_{k+1} = A x + B u + b, dpi_k = p_{k+1} + P_{k+1} x_{k+1}.
  dx[0].setZero();
  for (int k = 0; k < N; ++k) {
    typename Z::VecU w = typename Z::template CMap<typename Z::VecU>(l_vec[k].data());
    if (k > 0) w += CMatUX(Lt[k].data()) * CX(dx[k].data());
    CMatUU(L[k].data()).transpose().template triangularView<Eigen::Upper>().solveInPlace(w);
    MU(du[k].data()) = -w;
    MX(dx[k + 1].data()) = CMatXX(A[k].data()) * CX(dx[k].data()) + CMatXU(B[k].data()) * MU(du[k].data()) +
                           CX(b[k].data());
    MX(dpi[k].data()) = CX(p_vec[k + 1].data()) + CMatXX(P[k + 1].data()) * CX(dx[k + 1].data());
  }
}

}  // namespace codrive::solver::riccati_fixed
