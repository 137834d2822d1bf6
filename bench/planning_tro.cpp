// TRO wall time, Ipopt iterations and time per iteration on the default circuit, and how the
// time grows with track length (the circuit scaled to 0.25 .. 4 km, ds = 0.5 m).
#include <benchmark/benchmark.h>

#include "planning/raceline.hpp"

namespace {

using namespace codrive;

const model::VehicleParams& vehicle() {
  static const model::VehicleParams p = model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  return p;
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
  for (auto _ : state) r = planning::solveTro(vehicle(), path);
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
  for (auto _ : state) r = planning::solveTro(vehicle(), path);
  state.counters["stages"] = path.size();
  state.counters["iterations"] = r.iterations;
  state.counters["ms_per_iteration"] = 1e3 * r.solve_time_s / std::max(1, r.iterations);
  state.counters["us_per_stage_iteration"] = 1e6 * r.solve_time_s / std::max(1, r.iterations) / path.size();
  state.counters["optimal"] = r.optimal;
}
BENCHMARK(BM_TroTrackLength)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
