// Interior-point solve of QPs dumped from the MPC-Curv closed loop (N = 40, nx = 7, nu = 3,
// ng = 14, soft rows), cold start, with the MPC's QP settings (config/mpc.yaml's solver section).
// One benchmark per dump: the three regression dumps in tests/solver/data, plus every
// mpc_qp_*.txt in the folder given by --qp_dir=<folder>. After the runs, a summary line gives the
// median and maximum solve time and iteration count over all dumps.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "solver/qp/ocp_qp_io.hpp"
#include "planning/mpc_settings.hpp"
#include "solver/qp/riccati_qp_solver.hpp"

namespace {

using namespace codrive::solver;

struct DumpResult {
  std::string name;
  double median_us = 0.0;
  int iterations = 0;
  QpStatus status = QpStatus::NumericalFailure;
};

std::vector<DumpResult> g_results;

const QpSettings& mpcQpSettings() {
  static const QpSettings s =
      codrive::planning::loadMpcSettings(std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml").sqp.qp;
  return s;
}

void solveDump(benchmark::State& state, const OcpQp& qp, std::size_t slot) {
  RiccatiQpSolver solver(qp.dims, mpcQpSettings());
  OcpQpSolution sol(qp.dims);
  std::vector<double> times_us;
  times_us.reserve(1 << 16);
  for (auto _ : state) {
    solver.solve(qp, sol);  // cold start: sol is output only
    benchmark::DoNotOptimize(sol.u[0].data());
    if (times_us.size() < times_us.capacity()) times_us.push_back(1e6 * solver.stats().solve_time_s);
  }
  const QpStats& st = solver.stats();
  if (st.status != QpStatus::Solved) state.SkipWithError(toString(st.status));
  state.counters["iterations"] = st.iterations;
  state.counters["solve_us"] = 1e6 * st.solve_time_s;
  state.counters["us_per_iteration"] = 1e6 * st.solve_time_s / std::max(1, st.iterations);
  if (!times_us.empty()) {
    std::nth_element(times_us.begin(), times_us.begin() + times_us.size() / 2, times_us.end());
    DumpResult& r = g_results[slot];
    r.median_us = times_us[times_us.size() / 2];
    r.iterations = st.iterations;
    r.status = st.status;
  }
}

std::vector<std::string> dumpFiles(int argc, char** argv) {
  std::vector<std::string> files;
  for (const char* name : {"mpc_qp_corner.txt", "mpc_qp_standing_start.txt", "mpc_qp_straight.txt"})
    files.push_back(std::string(CODRIVE_DATA_DIR) + "/tests/solver/data/" + name);
  for (int i = 1; i < argc; ++i) {
    const char* prefix = "--qp_dir=";
    if (std::strncmp(argv[i], prefix, std::strlen(prefix)) != 0) continue;
    std::vector<std::string> extra;
    for (const auto& entry : std::filesystem::directory_iterator(argv[i] + std::strlen(prefix))) {
      const std::string file = entry.path().filename().string();
      if (file.rfind("mpc_qp_", 0) == 0 && entry.path().extension() == ".txt")
        extra.push_back(entry.path().string());
    }
    std::sort(extra.begin(), extra.end());
    files.insert(files.end(), extra.begin(), extra.end());
  }
  return files;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> files = dumpFiles(argc, argv);
  // Remove --qp_dir before Google Benchmark sees the arguments.
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
    if (std::strncmp(argv[i], "--qp_dir=", 9) != 0) args.push_back(argv[i]);
  int bench_argc = static_cast<int>(args.size());
  benchmark::Initialize(&bench_argc, args.data());

  std::vector<OcpQp> qps;
  qps.reserve(files.size());
  for (const std::string& f : files) {
    qps.push_back(readOcpQp(f));
    g_results.push_back({std::filesystem::path(f).stem().string()});
  }
  for (std::size_t i = 0; i < qps.size(); ++i) {
    const OcpQp* qp = &qps[i];
    benchmark::RegisterBenchmark(("BM_MpcQpCold/" + g_results[i].name).c_str(),
                                 [qp, i](benchmark::State& st) { solveDump(st, *qp, i); })
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  std::vector<double> times, iterations;
  int failures = 0;
  for (const DumpResult& r : g_results) {
    if (r.median_us <= 0.0) continue;  // filtered out
    times.push_back(r.median_us);
    iterations.push_back(r.iterations);
    failures += r.status != QpStatus::Solved;
  }
  if (!times.empty())
    std::printf("MPC QP dumps: %zu, solve time median %.1f us, max %.1f us; iterations median %.1f, "
                "max %.0f; not solved %d\n",
                times.size(), median(times), *std::max_element(times.begin(), times.end()),
                median(iterations), *std::max_element(iterations.begin(), iterations.end()),
                failures);
  return 0;
}
