// MPC-Curv step time over closed-loop laps on the planning model (median, 99th percentile,
// maximum), and Ipopt on the same problems for comparison.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "planning/mpc_curv.hpp"
#include "loop/closed_loop.hpp"
#include "planning/mpc_file.hpp"
#include "track/reference_path.hpp"
#include "solver/nlp/ipopt_ocp_solver.hpp"

namespace {

using namespace codrive;

const sim::RaceSetup& race() {
  static const sim::RaceSetup r = [] {
    const std::string data = CODRIVE_DATA_DIR;
    sim::RaceInputs in;
    in.track = std::make_shared<const track::TrackFile>(track::readTrackFile(data + "/data/tracks/default_circuit.csv"));
    in.vehicle = model::loadVehicleParams(data + "/config/vehicle.yaml");
    in.mpc = planning::loadMpcFile(data + "/config/mpc.yaml");
    in.tro = planning::loadTroSettings(data + "/config/tro.yaml");
    in.stack = sim::loadStack(data + "/config/stacks.yaml", "full");
    return sim::prepareRace(in);
  }();
  return r;
}

void BM_MpcClosedLoopLap(benchmark::State& state) {
  sim::RunSummary s;
  for (auto _ : state) {
    sim::LoopOptions opt;
    opt.laps = 2;
    opt.keep_log = false;
    s = sim::runOnModel(race(), opt);
  }
  state.counters["solves"] = s.mpc.count;
  state.counters["median_ms"] = s.mpc.median_ms;
  state.counters["p99_ms"] = s.mpc.p99_ms;
  state.counters["max_ms"] = s.mpc.max_ms;
  state.counters["failures"] = s.mpc_failures;
  state.counters["qp_iterations_mean"] = s.mpc_qp_iterations_mean;
  state.counters["qp_iterations_max"] = s.mpc_qp_iterations_max;
}
BENCHMARK(BM_MpcClosedLoopLap)->Unit(benchmark::kSecond)->Iterations(1);

/// Ipopt on the MPC problems met along the TRO line (every 10th sample), warm-started from the
/// SQP's solution; the SQP's own time for the same tick beside it.
void BM_MpcIpoptReference(benchmark::State& state) {
  std::vector<double> ipopt_ms, sqp_ms;
  for (auto _ : state) {
    planning::MpcCurv mpc(race().vehicle, race().mpc, race().line, race().track);
    for (int k = 0; k < race().line.size(); k += 10) {
      planning::MpcEstimate e;
      e.t_s = k * 0.025;
      e.s_m = race().line.s_m[k];
      e.x = race().line.x[k];
      const planning::MpcPlan& plan = mpc.step(e);
      sqp_ms.push_back(1e3 * plan.solve_time_s);
      planning::MpcProblem problem = mpc.problem();
      std::vector<Eigen::VectorXd> z = mpc.warmStart();
      Eigen::VectorXd xt = mpc.warmStartTerminal();
      problem.setInitialGuess(&z, &xt);
      solver::IpoptSettings is;
      is.threads = 1;
      is.tolerance = 1e-6;
      is.constraint_tolerance = 1e-6;
      ipopt_ms.push_back(1e3 * solver::solveWithIpopt(problem, is).solve_time_s);
      mpc.reset();
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  state.counters["ipopt_median_ms"] = median(ipopt_ms);
  state.counters["ipopt_max_ms"] = *std::max_element(ipopt_ms.begin(), ipopt_ms.end());
  state.counters["sqp_median_ms"] = median(sqp_ms);
  state.counters["speedup_median"] = median(ipopt_ms) / median(sqp_ms);
}
BENCHMARK(BM_MpcIpoptReference)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
