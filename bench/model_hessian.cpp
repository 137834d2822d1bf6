// Exact stage Hessians of the model's Lagrangian (cost + lam^T path constraints + mu^T dynamics):
// the second-order jet the solvers use against Eigen's AutoDiffScalar nested twice.
#include <benchmark/benchmark.h>

#include "model/autodiff.hpp"
#include "model/constraints.hpp"
#include "model/cost.hpp"

namespace {

using namespace codrive::model;
using Z = Eigen::Matrix<double, kNz, 1>;

struct Lagrangian {
  VehicleParams p = loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");  // the bundled car
  PathPoint pp{0.08, 1.6, 1.4, 0.3};
  CostWeights w{1e-9, 0.05, 1e-8, 1.0, 5.0};

  template <class T>
  T operator()(const Eigen::Matrix<T, kNz, 1>& z) const {
    const StateT<T> x = z.template head<kNx>();
    const InputT<T> u = z.template tail<kNu>();
    const StateT<T> xdot = timeDerivative(p, x, u, pp.kappa_radpm);
    const ConstraintsT<T> g = pathConstraints(p, x, pp);
    T lag = stageCost(p, w, x, u, pp.kappa_radpm, pp.n_ref_m);
    for (int i = 0; i < kNx; ++i) lag += (0.1 * i + 0.2) * xdot(i);
    for (int i = 0; i < kNg; ++i) lag += (0.05 * i + 0.1) * g(i);
    return lag;
  }
};

Z stagePoint() {
  Z z;
  z << 0.4, 0.1, 11.0, 0.3, 0.6, 400.0, 0.08, 200.0, 0.1, 150.0;
  return z;
}

void BM_StageHessianJet(benchmark::State& state) {
  const Lagrangian f;
  Z z = stagePoint(), grad;
  Eigen::Matrix<double, kNz, kNz> hess;
  double v;
  for (auto _ : state) {
    valueGradientHessian<kNz>(f, z, v, grad, hess);
    benchmark::DoNotOptimize(hess.data());
  }
}
BENCHMARK(BM_StageHessianJet)->Unit(benchmark::kMicrosecond);

void BM_StageHessianNestedAutoDiff(benchmark::State& state) {
  using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, kNz, 1>>;
  using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, kNz, 1>>;
  const Lagrangian f;
  const Z z = stagePoint();
  Eigen::Matrix<double, kNz, kNz> hess;
  for (auto _ : state) {
    Eigen::Matrix<Outer, kNz, 1> za;
    for (int i = 0; i < kNz; ++i) {
      za(i).value() = Inner(z(i), kNz, i);
      za(i).derivatives().resize(kNz);
      for (int j = 0; j < kNz; ++j) za(i).derivatives()(j) = Inner(i == j ? 1.0 : 0.0, Eigen::Matrix<double, kNz, 1>::Zero());
    }
    const Outer out = f(za);
    for (int i = 0; i < kNz; ++i) hess.row(i) = out.derivatives()(i).derivatives().transpose();
    benchmark::DoNotOptimize(hess.data());
  }
}
BENCHMARK(BM_StageHessianNestedAutoDiff)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
