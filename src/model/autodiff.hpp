#pragma once
// Forward-mode automatic differentiation: first derivatives on Eigen's AutoDiffScalar, exact
// second derivatives on Jet2 (value, gradient and Hessian in one pass). Used for every Jacobian
// and Hessian the solvers need, from the same templated model code.
#include <array>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "model/second_order_jet.hpp"

namespace codrive::model {

template <int N>
using Ad1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

/// Value and Jacobian of a vector function f: R^N -> R^M given as a generic lambda
/// `f(const Eigen::Matrix<T, N, 1>& z) -> Eigen::Matrix<T, M, 1>`.
template <int N, int M, class F>
void valueAndJacobian(const F& f, const Eigen::Matrix<double, N, 1>& z, Eigen::Matrix<double, M, 1>& value,
                      Eigen::Matrix<double, M, N>& jac) {
  Eigen::Matrix<Ad1<N>, N, 1> za;
  for (int i = 0; i < N; ++i) za(i) = Ad1<N>(z(i), N, i);
  const Eigen::Matrix<Ad1<N>, M, 1> out = f(za);
  for (int j = 0; j < M; ++j) {
    value(j) = out(j).value();
    jac.row(j) = out(j).derivatives().transpose();
  }
}

/// Value, gradient and Hessian of a scalar function f: R^N -> R given as a generic lambda
/// `f(const Eigen::Matrix<T, N, 1>& z) -> T` (second-order forward mode, Jet2).
template <int N, class F>
void valueGradientHessian(const F& f, const Eigen::Matrix<double, N, 1>& z, double& value,
                          Eigen::Matrix<double, N, 1>& grad, Eigen::Matrix<double, N, N>& hess) {
  Eigen::Matrix<Jet2<N>, N, 1> za;
  for (int i = 0; i < N; ++i) za(i) = Jet2<N>::variable(z(i), i);
  unpack(Jet2<N>(f(za)), value, grad, hess);
}

/// Adds the Hessian of f: R^N -> R in the M variables `vars` of z (the others held at their
/// values) to the matching block of `hess`. It is f's whole Hessian when f depends on those
/// variables alone, and costs an M-variable jet: M (M + 1) / 2 Hessian entries per operation
/// instead of N (N + 1) / 2.
template <int M, int N, class F>
void addHessianInVariables(const F& f, const Eigen::Matrix<double, N, 1>& z, const std::array<int, M>& vars,
                           Eigen::Matrix<double, N, N>& hess) {
  Eigen::Matrix<Jet2<M>, N, 1> za;
  for (int i = 0; i < N; ++i) za(i) = Jet2<M>(z(i));
  for (int a = 0; a < M; ++a) za(vars[a]) = Jet2<M>::variable(z(vars[a]), a);
  const Jet2<M> y = f(za);
  for (int a = 0, p = 0; a < M; ++a)
    for (int b = a; b < M; ++b, ++p) {
      hess(vars[a], vars[b]) += y.h[p];
      if (b != a) hess(vars[b], vars[a]) += y.h[p];
    }
}

}  // namespace codrive::model
