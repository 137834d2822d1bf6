// Frenet projection cost (local from a guess, as the MPC at 40 Hz and the simulator at 1 kHz
// use it; global without one), point queries, and track construction.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "track/reference_path.hpp"

namespace {

using codrive::track::ReferencePath;

const ReferencePath& track(const std::string& which) {
  static const ReferencePath circuit =
      codrive::track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv");
  static const ReferencePath monza =
      codrive::track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/monza_centerline.csv");
  return which == "monza" ? monza : circuit;
}

struct Query {
  double x, y, s_true;
};

std::vector<Query> queries(const ReferencePath& p) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> us(0.0, p.length()), un(-0.9, 0.9);
  std::vector<Query> q;
  for (int i = 0; i < 4096; ++i) {
    const double s = us(rng);
    const double n = un(rng) * (un(rng) > 0 ? p.widthLeft(s) : p.widthRight(s));
    const Eigen::Vector2d xy = p.toCartesian(s, n);
    q.push_back({xy.x(), xy.y(), s});
  }
  return q;
}

void projectLocal(benchmark::State& state, const std::string& which, double guess_error_m) {
  const ReferencePath& p = track(which);
  const auto q = queries(p);
  std::size_t i = 0;
  for (auto _ : state) {
    const Query& c = q[i++ & 4095];
    benchmark::DoNotOptimize(p.project(c.x, c.y, 0.1, c.s_true + guess_error_m));
  }
}

void projectGlobal(benchmark::State& state, const std::string& which) {
  const ReferencePath& p = track(which);
  const auto q = queries(p);
  std::size_t i = 0;
  for (auto _ : state) {
    const Query& c = q[i++ & 4095];
    benchmark::DoNotOptimize(p.project(c.x, c.y, 0.1));
  }
}

void pointQueries(benchmark::State& state) {
  const ReferencePath& p = track("circuit");
  double s = 0.0;
  for (auto _ : state) {
    s += 0.37;
    benchmark::DoNotOptimize(p.position(s));
    benchmark::DoNotOptimize(p.curvature(s));
    benchmark::DoNotOptimize(p.widthLeft(s));
  }
}

void load(benchmark::State& state, const std::string& file) {
  for (auto _ : state) benchmark::DoNotOptimize(codrive::track::loadTrack(file));
}

BENCHMARK_CAPTURE(projectLocal, circuit_guess_2cm, std::string("circuit"), 0.02);
BENCHMARK_CAPTURE(projectLocal, circuit_guess_50cm, std::string("circuit"), 0.5);
BENCHMARK_CAPTURE(projectLocal, circuit_guess_3m, std::string("circuit"), 3.0);
BENCHMARK_CAPTURE(projectLocal, monza_guess_50cm, std::string("monza"), 0.5);
BENCHMARK_CAPTURE(projectGlobal, circuit, std::string("circuit"));
BENCHMARK_CAPTURE(projectGlobal, monza, std::string("monza"));
BENCHMARK(pointQueries);
BENCHMARK_CAPTURE(load, fsg2019_centerline_csv,
                  std::string(CODRIVE_DATA_DIR) + "/data/tracks/fsg2019_centerline.csv")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, fsg2019_cones_yaml, std::string(CODRIVE_DATA_DIR) + "/data/tracks/fsg2019_cones.yaml")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, monza_centerline_csv, std::string(CODRIVE_DATA_DIR) + "/data/tracks/monza_centerline.csv")
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
