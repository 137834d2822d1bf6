#pragma once
// Forward-mode automatic differentiation: first derivatives on Eigen's AutoDiffScalar, exact
// second derivatives on Jet2 (value, gradient and Hessian in one pass). Used for every Jacobian
// and Hessian the solvers need, from the same templated model code.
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

}  // namespace codrive::model
