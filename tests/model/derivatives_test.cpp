// Every derivative of the planning model (first and second order, from automatic
// differentiation) against central finite differences.
#include <gtest/gtest.h>

#include <random>

#include "model/autodiff.hpp"
#include "model/constraints.hpp"
#include "model/cost.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::model {
namespace {

using Z = Eigen::Matrix<double, kNz, 1>;

/// Random states across the operating range (including low speed, where the kinematic blend is
/// active) and random inputs.
std::vector<Z> samplePoints() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Z> pts;
  for (double vx : {0.5, 1.8, 2.4, 6.0, 14.0, 25.0}) {
    for (int i = 0; i < 6; ++i) {
      Z z;
      z << 0.8 * u(rng), 0.3 * u(rng), vx * (1.0 + 0.05 * u(rng)), 0.1 * vx * u(rng), 1.2 * u(rng),
          1500.0 * u(rng), 0.3 * u(rng), 8000.0 * u(rng), 0.8 * u(rng), 800.0 * u(rng);
      pts.push_back(z);
    }
  }
  return pts;
}

/// Stage functions stacked into one vector: time derivative, spatial derivative, constraints,
/// and the MPC stage cost; every model output the solvers differentiate.
constexpr int kOut = kNx + kNx + kNg + 1;
template <class T>
Eigen::Matrix<T, kOut, 1> allOutputs(const Eigen::Matrix<T, kNz, 1>& z) {
  static const VehicleParams p = [] {
    VehicleParams q = testing::bundledVehicle();  // distinct axles, so every per-axle term is checked on its own
    q.tyre_front = {11.0, 1.45, 1.55};
    q.tyre_rear = {13.5, 1.32, 1.68};
    return q;
  }();
  const CostWeights w{1e-9, 0.05, 1e-8, 1.0, 0.3};  // the shipped R and q_beta, a path cost
  const double kappa = 0.07;
  const PathPoint pp{kappa, 1.4, 1.6};
  const StateT<T> x = z.template head<kNx>();
  const InputT<T> u = z.template tail<kNu>();
  Eigen::Matrix<T, kOut, 1> out;
  out.template segment<kNx>(0) = timeDerivative(p, x, u, kappa);
  out.template segment<kNx>(kNx) = spatialDerivative(p, x, u, kappa);
  out.template segment<kNg>(2 * kNx) = pathConstraints(p, x, pp);
  out(kOut - 1) = stageCost(p, w, x, u, kappa);
  return out;
}

Z stepSizes() {
  Z h;
  h << 1e-5, 1e-6, 1e-5, 1e-5, 1e-6, 1e-2, 1e-6, 1e-1, 1e-6, 1e-2;
  return h;
}

bool near(double a, double b, double rel, double abs_floor) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + abs_floor;
}

TEST(ModelDerivatives, JacobianMatchesCentralDifferences) {
  const Z h = stepSizes();
  for (const Z& z : samplePoints()) {
    if (z(X::kVx) < 3.0 && z(X::kVx) > 1.5) continue;  // C1 blend: checked in the next test
    Eigen::Matrix<double, kOut, 1> val;
    Eigen::Matrix<double, kOut, kNz> jac;
    valueAndJacobian<kNz, kOut>([](const auto& zz) { return allOutputs(zz); }, z, val, jac);
    EXPECT_TRUE(val.isApprox(allOutputs<double>(z)));
    for (int j = 0; j < kNz; ++j) {
      Z zp = z, zm = z;
      zp(j) += h(j);
      zm(j) -= h(j);
      const Eigen::Matrix<double, kOut, 1> fd = (allOutputs<double>(zp) - allOutputs<double>(zm)) / (2.0 * h(j));
      for (int i = 0; i < kOut; ++i) {
        // absolute floor scaled by the output's own size and the input's step
        const double floor = 1e-7 * (1.0 + std::abs(val(i))) / (h(j) * 1e5);
        EXPECT_TRUE(near(jac(i, j), fd(i), 1e-5, floor))
            << "output " << i << " wrt z" << j << " at vx=" << z(X::kVx) << ": ad " << jac(i, j) << " fd " << fd(i);
      }
    }
  }
}

TEST(ModelDerivatives, JacobianInsideLowSpeedBlend) {
  // In the blend region the model is C1: the first derivatives must still match.
  const Z h = stepSizes();
  for (const Z& z : samplePoints()) {
    if (!(z(X::kVx) < 3.0 && z(X::kVx) > 1.5)) continue;
    Eigen::Matrix<double, kOut, 1> val;
    Eigen::Matrix<double, kOut, kNz> jac;
    valueAndJacobian<kNz, kOut>([](const auto& zz) { return allOutputs(zz); }, z, val, jac);
    for (int j = 0; j < kNz; ++j) {
      Z zp = z, zm = z;
      zp(j) += h(j);
      zm(j) -= h(j);
      const Eigen::Matrix<double, kOut, 1> fd = (allOutputs<double>(zp) - allOutputs<double>(zm)) / (2.0 * h(j));
      for (int i = 0; i < kOut; ++i)
        EXPECT_TRUE(near(jac(i, j), fd(i), 1e-5, 1e-7 * (1.0 + std::abs(val(i))) / (h(j) * 1e5)))
            << "output " << i << " wrt z" << j;
    }
  }
}

TEST(ModelDerivatives, HessianMatchesCentralDifferencesOfGradient) {
  const Z h = stepSizes();
  for (const Z& z : samplePoints()) {
    if (z(X::kVx) < 3.5) continue;  // second derivatives exist where the model is smooth (C2)
    for (int out = 0; out < kOut; ++out) {
      auto scalar = [out](const auto& zz) { return allOutputs(zz)(out); };
      double v;
      Z grad;
      Eigen::Matrix<double, kNz, kNz> hess;
      valueGradientHessian<kNz>(scalar, z, v, grad, hess);
      EXPECT_TRUE((hess - hess.transpose()).norm() <= 1e-9 * (1.0 + hess.norm()));
      auto gradient = [&](const Z& zz) {
        Eigen::Matrix<double, 1, 1> val;
        Eigen::Matrix<double, 1, kNz> j;
        valueAndJacobian<kNz, 1>(
            [out](const auto& q) {
              using T = typename std::decay_t<decltype(q)>::Scalar;
              return Eigen::Matrix<T, 1, 1>(allOutputs(q)(out));
            },
            zz, val, j);
        return Z(j.transpose());
      };
      EXPECT_TRUE(gradient(z).isApprox(grad, 1e-12));
      for (int j = 0; j < kNz; ++j) {
        Z zp = z, zm = z;
        zp(j) += h(j);
        zm(j) -= h(j);
        const Z fd = (gradient(zp) - gradient(zm)) / (2.0 * h(j));
        for (int i = 0; i < kNz; ++i) {
          const double floor = 1e-7 * (1.0 + std::abs(grad(i))) / (h(j) * 1e5);
          EXPECT_TRUE(near(hess(i, j), fd(i), 1e-5, floor))
              << "output " << out << " d2/dz" << i << "dz" << j << ": ad " << hess(i, j) << " fd " << fd(i);
        }
      }
    }
  }
}

}  // namespace
}  // namespace codrive::model
