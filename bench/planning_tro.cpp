// TRO wall time, iterations and time per iteration on the default circuit, and how the time
// grows with track length (the circuit scaled to 0.25 .. 4 km, ds = 0.5 m); codrive's own
// interior-point solver against Ipopt on the competition tracks (FSG 2019 and 2023, cones and
// centre lines, ds = 0.5 m, both in the same run), the own solver on long circuits (Norisring at
// 0.5 m, Monza at 1 m: microseconds per stage and iteration), and what the quasi-steady trim
// guess saves Ipopt. Targets on a quiet machine: each FSG problem within 1 s and at least 4x
// faster than Ipopt; the time per stage-iteration on Monza within 1.5x of FSG's.
#include <benchmark/benchmark.h>

#include "planning/raceline.hpp"

namespace {

using namespace codrive;

const model::VehicleParams& vehicle() {
  static const model::VehicleParams p = model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  return p;
}

/// The shipped TRO tuning (config/tro.yaml).
const planning::TroSettings& tro() {
  static const planning::TroSettings s = planning::loadTroSettings(std::string(CODRIVE_DATA_DIR) + "/config/tro.yaml");
  return s;
}

planning::PathSamples scaledCircuit(double length_m) {
  static const track::ReferencePath base =
      track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv");
  const double k = length_m / base.length();
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> wl, wr;
  for (double s = 0.0; s < base.length(); s += 1.0) {
    pts.push_back(k * base.position(s));
    wl.push_back(base.widthLeft(s) - track::kStackTrackMargin_m);
    wr.push_back(base.widthRight(s) - track::kStackTrackMargin_m);
  }
  track::TrackOptions opt;
  opt.smoothing = 0.0;
  return planning::samplePath(track::makeReferencePath(pts, wl, wr, "scaled", opt), 0.5);
}

void BM_TroDefaultCircuit(benchmark::State& state) {
  track::TrackOptions opt;
  opt.safety_margin_m = track::kStackTrackMargin_m;
  const track::ReferencePath t = track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv", opt);
  const planning::PathSamples path = planning::samplePath(t, 0.5);
  planning::TroResult r;
  for (auto _ : state) r = planning::solveTro(vehicle(), path, tro());
  state.counters["stages"] = path.size();
  state.counters["iterations"] = r.iterations;
  state.counters["ms_per_iteration"] = 1e3 * r.solve_time_s / std::max(1, r.iterations);
  state.counters["lap_time_s"] = r.lap_time_s;
  state.counters["optimal"] = r.optimal;
}
BENCHMARK(BM_TroDefaultCircuit)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_TroTrackLength(benchmark::State& state) {
  const planning::PathSamples path = scaledCircuit(static_cast<double>(state.range(0)));
  planning::TroResult r;
  for (auto _ : state) r = planning::solveTro(vehicle(), path, tro());
  state.counters["stages"] = path.size();
  state.counters["iterations"] = r.iterations;
  state.counters["ms_per_iteration"] = 1e3 * r.solve_time_s / std::max(1, r.iterations);
  state.counters["us_per_stage_iteration"] = 1e6 * r.solve_time_s / std::max(1, r.iterations) / path.size();
  state.counters["optimal"] = r.optimal;
}
BENCHMARK(BM_TroTrackLength)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond)->Iterations(1);

planning::PathSamples bundledTrack(const std::string& file, double ds_m) {
  track::TrackOptions opt;
  opt.safety_margin_m = track::kStackTrackMargin_m;
  return planning::samplePath(track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/" + file, opt), ds_m);
}

void report(benchmark::State& state, const planning::PathSamples& path, const planning::TroResult& r,
            const std::string& prefix) {
  state.counters[prefix + "wall_s"] = r.solve_time_s;
  state.counters[prefix + "iterations"] = r.iterations;
  state.counters[prefix + "lap_time_s"] = r.lap_time_s;
  state.counters[prefix + "optimal"] = r.optimal;
  state.counters[prefix + "us_per_stage_iteration"] = 1e6 * r.solve_time_s / std::max(1, r.iterations) / path.size();
}

/// Both solvers on one track, in the same run.
void BM_TroSolvers(benchmark::State& state, const std::string& file) {
  const planning::PathSamples path = bundledTrack(file, 0.5);
  planning::TroSettings own = tro(), ref = tro();
  own.solver = "codrive";
  ref.solver = "ipopt";
  planning::TroResult a, b;
  for (auto _ : state) {
    a = planning::solveTro(vehicle(), path, own);
    b = planning::solveTro(vehicle(), path, ref);
  }
  state.counters["stages"] = path.size();
  report(state, path, a, "codrive_");
  report(state, path, b, "ipopt_");
  state.counters["speedup"] = b.solve_time_s / std::max(1e-9, a.solve_time_s);
  state.counters["lap_time_difference_percent"] = 100.0 * (a.lap_time_s - b.lap_time_s) / b.lap_time_s;
}
BENCHMARK_CAPTURE(BM_TroSolvers, fsg2019_cones, std::string("fsg2019_cones.csv"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_TroSolvers, fsg2019_centerline, std::string("fsg2019_centerline.csv"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_TroSolvers, fsg2023_cones, std::string("fsg2023_cones.csv"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_TroSolvers, fsg2023_centerline, std::string("fsg2023_centerline.csv"))->Unit(benchmark::kSecond)->Iterations(1);

/// The own solver on a long circuit.
void BM_TroLongCircuit(benchmark::State& state, const std::string& file, double ds_m) {
  const planning::PathSamples path = bundledTrack(file, ds_m);
  planning::TroSettings s = tro();
  s.ocp_ipm.max_time_s = 900.0;  // measured to the optimum even on a loaded machine (default: 120 s)
  planning::TroResult r;
  for (auto _ : state) r = planning::solveTro(vehicle(), path, s);
  state.counters["stages"] = path.size();
  report(state, path, r, "codrive_");
}
BENCHMARK_CAPTURE(BM_TroLongCircuit, norisring_0_5m, std::string("norisring_centerline.csv"), 0.5)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_TroLongCircuit, monza_1m, std::string("monza_centerline.csv"), 1.0)->Unit(benchmark::kSecond)->Iterations(1);

/// Ipopt from the speed profile with zero lateral states against the quasi-steady trim.
void BM_TroInitialGuess(benchmark::State& state, const std::string& file) {
  const planning::PathSamples path = bundledTrack(file, 0.5);
  planning::TroSettings plain = tro(), trim = tro();
  plain.solver = trim.solver = "ipopt";
  plain.trim_initial_guess = false;
  planning::TroResult a, b;
  for (auto _ : state) {
    a = planning::solveTro(vehicle(), path, plain);
    b = planning::solveTro(vehicle(), path, trim);
  }
  report(state, path, a, "speed_profile_guess_");
  report(state, path, b, "trim_guess_");
}
BENCHMARK_CAPTURE(BM_TroInitialGuess, fsg2019_cones, std::string("fsg2019_cones.csv"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_TroInitialGuess, fsg2019_centerline, std::string("fsg2019_centerline.csv"))->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
