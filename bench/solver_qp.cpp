// OCP-QP solver timing for the MPC size (nx = 7, nu = 3, ng = 6) over horizons N = 20..160:
// one full interior-point solve (cold and warm) and one Riccati factorisation + solve. Both must
// grow linearly in N.
#include <benchmark/benchmark.h>

#include "random_ocp_qp.hpp"
#include "solver/qp/riccati_qp_solver.hpp"
#include "solver/qp/riccati_recursion.hpp"

namespace {

using namespace codrive::solver;

OcpQp mpcSizedQp(int N) {
  test::RandomQpOptions options;
  options.seed = 42;
  options.soft_fraction = 0.2;
  options.dynamics_spread = 0.05;  // long horizons: keep the random dynamics near-neutral
  options.dynamics_diagonal = 0.97;
  return test::randomOcpQp(OcpQpDims::uniform(N, 7, 3, 6, true), options);
}

void BM_QpSolveCold(benchmark::State& state) {
  const OcpQp qp = mpcSizedQp(static_cast<int>(state.range(0)));
  QpSettings settings;
  settings.refinement_steps = static_cast<int>(state.range(1));
  RiccatiQpSolver solver(qp.dims, settings);
  OcpQpSolution sol(qp.dims);
  for (auto _ : state) {
    if (solver.solve(qp, sol) != QpStatus::Solved) state.SkipWithError(toString(solver.stats().status));
    benchmark::DoNotOptimize(sol.u[0].data());
  }
  state.counters["iterations"] = solver.stats().iterations;
  state.counters["us_per_iteration"] =
      1e6 * solver.stats().solve_time_s / std::max(1, solver.stats().iterations);
  state.SetComplexityN(state.range(0));
}

void BM_QpSolveWarm(benchmark::State& state) {
  // Warm start from the solution of a problem with a slightly different initial state.
  OcpQp qp = mpcSizedQp(static_cast<int>(state.range(0)));
  OcpQpSolution previous(qp.dims);
  RiccatiQpSolver(qp.dims).solve(qp, previous);
  qp.x0.array() += 1e-3;
  QpSettings settings;
  settings.warm_start = true;
  RiccatiQpSolver solver(qp.dims, settings);
  OcpQpSolution sol(qp.dims);
  for (auto _ : state) {
    sol = previous;  // same sizes: no allocation
    if (solver.solve(qp, sol) != QpStatus::Solved) state.SkipWithError(toString(solver.stats().status));
    benchmark::DoNotOptimize(sol.u[0].data());
  }
  state.counters["iterations"] = solver.stats().iterations;
  state.SetComplexityN(state.range(0));
}

void BM_RiccatiFactorizeSolve(benchmark::State& state) {
  const OcpQp qp = mpcSizedQp(static_cast<int>(state.range(0)));
  const int N = qp.dims.N;
  RiccatiRecursion riccati(qp.dims);
  std::vector<Eigen::VectorXd> dx, du, dpi;
  for (int k = 0; k <= N; ++k) {
    dx.push_back(Eigen::VectorXd::Zero(qp.dims.nx[k]));
    du.push_back(Eigen::VectorXd::Zero(qp.dims.nu[k]));
    if (k < N) dpi.push_back(Eigen::VectorXd::Zero(qp.dims.nx[k + 1]));
  }
  for (auto _ : state) {
    if (!riccati.factorize(qp.A, qp.B, qp.Q, qp.R, qp.S, 1e-12, 1e-4))
      state.SkipWithError("factorisation failed");
    riccati.solve(qp.A, qp.B, qp.q, qp.r, qp.b, dx, du, dpi);
    benchmark::DoNotOptimize(du[0].data());
  }
  state.SetComplexityN(state.range(0));
}

}  // namespace

BENCHMARK(BM_QpSolveCold)->ArgsProduct({{20, 40, 80, 160}, {0, 3}})->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_QpSolveWarm)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_RiccatiFactorizeSolve)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);

BENCHMARK_MAIN();
