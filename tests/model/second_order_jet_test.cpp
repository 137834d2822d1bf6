// Second-order jets: every elementary rule against closed-form derivatives, and the model's
// Hessians against forward-over-forward differentiation with Eigen's AutoDiffScalar.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "model/autodiff.hpp"
#include "model/constraints.hpp"
#include "model/cost.hpp"
#include "model/vehicle_params.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::model {
namespace {

using J2 = Jet2<2>;
using V2 = Eigen::Matrix<double, 2, 1>;
using M2 = Eigen::Matrix<double, 2, 2>;

struct Derivatives {
  double value;
  V2 grad;
  M2 hess;
};

template <class F>
Derivatives ofJet(const F& f, double x, double y) {
  Derivatives d;
  unpack(f(J2::variable(x, 0), J2::variable(y, 1)), d.value, d.grad, d.hess);
  return d;
}

void expectDerivatives(const Derivatives& d, double value, const V2& grad, const M2& hess) {
  const double tol = 1e-12 * (1.0 + std::abs(value) + grad.norm() + hess.norm());
  EXPECT_NEAR(d.value, value, tol);
  EXPECT_LE((d.grad - grad).norm(), tol) << d.grad.transpose() << " vs " << grad.transpose();
  EXPECT_LE((d.hess - hess).norm(), tol) << d.hess << "\nvs\n" << hess;
}

TEST(SecondOrderJet, ProductAndQuotientRules) {
  const double x = 1.3, y = -0.7;
  // f = x^2 y: f_x = 2xy, f_y = x^2, f_xx = 2y, f_xy = 2x, f_yy = 0.
  expectDerivatives(ofJet([](const J2& a, const J2& b) { return a * a * b; }, x, y), x * x * y,
                    V2(2 * x * y, x * x), (M2() << 2 * y, 2 * x, 2 * x, 0).finished());
  // f = x / y: f_x = 1/y, f_y = -x/y^2, f_xx = 0, f_xy = -1/y^2, f_yy = 2x/y^3.
  expectDerivatives(ofJet([](const J2& a, const J2& b) { return a / b; }, x, y), x / y,
                    V2(1 / y, -x / (y * y)),
                    (M2() << 0, -1 / (y * y), -1 / (y * y), 2 * x / (y * y * y)).finished());
  // f = 3 / x - 2 x + 1 + y / 4.
  expectDerivatives(ofJet([](const J2& a, const J2& b) { return 3.0 / a - 2.0 * a + 1.0 + b / 4.0; }, x, y),
                    3 / x - 2 * x + 1 + y / 4, V2(-3 / (x * x) - 2, 0.25),
                    (M2() << 6 / (x * x * x), 0, 0, 0).finished());
}

TEST(SecondOrderJet, ElementaryFunctionsOfASum) {
  // f(x + 2y) = h(u): gradient h' (1, 2), Hessian h'' [1 2; 2 4].
  const double x = 0.4, y = 0.15, u = x + 2 * y;
  const M2 outer = (M2() << 1, 2, 2, 4).finished();
  struct Case {
    std::function<J2(const J2&)> jet;
    double h, h1, h2;
  };
  const double t = std::tan(u);
  const Case cases[] = {
      {[](const J2& a) { return sin(a); }, std::sin(u), std::cos(u), -std::sin(u)},
      {[](const J2& a) { return cos(a); }, std::cos(u), -std::sin(u), -std::cos(u)},
      {[](const J2& a) { return tan(a); }, t, 1 + t * t, 2 * t * (1 + t * t)},
      {[](const J2& a) { return atan(a); }, std::atan(u), 1 / (1 + u * u), -2 * u / ((1 + u * u) * (1 + u * u))},
      {[](const J2& a) { return sqrt(a); }, std::sqrt(u), 0.5 / std::sqrt(u), -0.25 / (u * std::sqrt(u))},
  };
  for (const Case& c : cases)
    expectDerivatives(ofJet([&](const J2& a, const J2& b) { return c.jet(a + 2.0 * b); }, x, y), c.h,
                      V2(c.h1, 2 * c.h1), c.h2 * outer);
}

TEST(SecondOrderJet, Atan2InEveryQuadrant) {
  for (const auto& [y, x] : {std::pair{0.3, 1.2}, {0.8, -0.5}, {-0.6, -1.1}, {-0.9, 0.2}}) {
    const double r2 = x * x + y * y, r4 = r2 * r2;
    // d/dy = x / r2, d/dx = -y / r2 (variables ordered y, x).
    expectDerivatives(ofJet([](const J2& a, const J2& b) { return atan2(a, b); }, y, x), std::atan2(y, x),
                      V2(x / r2, -y / r2),
                      (M2() << -2 * x * y / r4, (y * y - x * x) / r4, (y * y - x * x) / r4, 2 * x * y / r4).finished());
  }
}

TEST(SecondOrderJet, ComparisonsAndCompoundAssignmentUseTheValue) {
  J2 a = J2::variable(2.0, 0), b = J2::variable(3.0, 1);
  EXPECT_TRUE(a < b && a <= 2.0 && 3.0 >= b && a != b && !(a == b) && b > 2.5);
  J2 c = a;
  c *= b;
  c += 1.0;
  c -= a;
  c /= b;  // (a b + 1 - a) / b = a + (1 - a) / b
  Derivatives d;
  unpack(c, d.value, d.grad, d.hess);
  expectDerivatives(d, 2.0 + (1.0 - 2.0) / 3.0, V2(1.0 - 1.0 / 3.0, -(1.0 - 2.0) / 9.0),
                    (M2() << 0, 1.0 / 9.0, 1.0 / 9.0, 2.0 * (1.0 - 2.0) / 27.0).finished());
}

// The model's Lagrangian-type functions: Jet2 against Eigen's nested AutoDiffScalar.
template <int N>
using Nested = Eigen::AutoDiffScalar<Eigen::Matrix<Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>, N, 1>>;

template <int N, class F>
Eigen::Matrix<double, N, N> nestedHessian(const F& f, const Eigen::Matrix<double, N, 1>& z) {
  using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
  Eigen::Matrix<Nested<N>, N, 1> za;
  for (int i = 0; i < N; ++i) {
    za(i).value() = Inner(z(i), N, i);
    za(i).derivatives().resize(N);
    for (int j = 0; j < N; ++j) za(i).derivatives()(j) = Inner(i == j ? 1.0 : 0.0, Eigen::Matrix<double, N, 1>::Zero());
  }
  const Nested<N> out = f(za);
  Eigen::Matrix<double, N, N> h;
  for (int i = 0; i < N; ++i) h.row(i) = out.derivatives()(i).derivatives().transpose();
  return h;
}

TEST(SecondOrderJet, ModelHessiansMatchNestedAutoDiff) {
  const VehicleParams& p = testing::bundledVehicle();
  const PathPoint pp{0.08, 1.6, 1.4, 0.3};
  const CostWeights w{1e-9, 0.05, 1e-8, 1.0, 5.0};
  Eigen::Matrix<double, kNz, 1> z;
  z << 0.4, 0.1, 11.0, 0.3, 0.6, 400.0, 0.08, 200.0, 0.1, 150.0;
  Eigen::Matrix<double, kNg, 1> lam;
  for (int i = 0; i < kNg; ++i) lam(i) = 0.1 * (i + 1);
  const auto lagrangian = [&](const auto& zz) {
    using T = typename std::decay_t<decltype(zz)>::Scalar;
    StateT<T> x = zz.template head<kNx>();
    InputT<T> u = zz.template tail<kNu>();
    const StateT<T> xdot = timeDerivative(p, x, u, pp.kappa_radpm);
    const ConstraintsT<T> g = pathConstraints(p, x, pp);
    T lag = stageCost(p, w, x, u, pp.kappa_radpm, pp.n_ref_m);
    for (int i = 0; i < kNx; ++i) lag += (0.2 * i - 0.5) * xdot(i);
    for (int i = 0; i < kNg; ++i) lag += lam(i) * g(i);
    return lag;
  };
  for (double vx : {11.0, 2.2}) {  // dynamic, and inside the low-speed blend
    z(X::kVx) = vx;
    double v;
    Eigen::Matrix<double, kNz, 1> grad;
    Eigen::Matrix<double, kNz, kNz> hess;
    valueGradientHessian<kNz>(lagrangian, z, v, grad, hess);
    const Eigen::Matrix<double, kNz, kNz> ref = nestedHessian<kNz>(lagrangian, z);
    EXPECT_LE((hess - ref).norm(), 1e-11 * (1.0 + ref.norm())) << "v_x " << vx << "\n" << hess - ref;
    EXPECT_NEAR(v, lagrangian(Eigen::Matrix<double, kNz, 1>(z)), 1e-12 * (1.0 + std::abs(v)));
  }
}

}  // namespace
}  // namespace codrive::model
