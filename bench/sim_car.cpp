// Real-time factor of the four-wheel plant at 1 kHz: simulated seconds per wall second
// (counter "realtime_x"; the goal is >= 500 on one core).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "sim/car/car.hpp"
#include "sim/car/delay_line.hpp"
#include "sim/car/estimator.hpp"

namespace {

using namespace codrive;

const sim::CarParams& vehicle() {
  static const sim::CarParams params =
      sim::loadCarParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  return params;
}

/// One simulated second of weaving at 15 m/s: combined slip on every wheel.
void BM_CarWeaving(benchmark::State& state) {
  sim::CarParams params = vehicle();
  params.integration.substeps_1 = static_cast<int>(state.range(0));
  sim::Car car(params);
  car.reset(0.0, 0.0, 0.0, 15.0);
  ActuatorCommand cmd;
  int k = 0;
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i, ++k) {
      cmd.steering_rad = 0.2 * std::sin(2.0 * k * 1e-3);
      cmd.torque_nm.fill(60.0 + 40.0 * std::sin(0.7 * k * 1e-3));
      car.step(cmd, 1e-3);
    }
    benchmark::DoNotOptimize(car.state().x_m);
  }
  state.counters["realtime_x"] = benchmark::Counter(
      static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CarWeaving)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);

/// One simulated second of a full-torque standing start (spinning wheels, limits active).
void BM_CarLaunch(benchmark::State& state) {
  sim::Car car(vehicle());
  ActuatorCommand cmd;
  cmd.torque_nm.fill(375.0);
  for (auto _ : state) {
    car.reset(0.0, 0.0, 0.0, 0.0);
    for (int i = 0; i < 1000; ++i) car.step(cmd, 1e-3);
    benchmark::DoNotOptimize(car.state().vx_mps);
  }
  state.counters["realtime_x"] = benchmark::Counter(
      static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CarLaunch)->Unit(benchmark::kMicrosecond);

/// Plant plus the estimator (noise, velocity filter and bias) and the sensor link's latency, as
/// the closed loop uses them.
void BM_CarWithEstimator(benchmark::State& state) {
  sim::Car car(vehicle());
  sim::Estimator estimator(vehicle().sensors, 1);
  sim::DelayLine<VehicleState> sensors(vehicle().delays.sensors_s, 1e-3, VehicleState{});
  car.reset(0.0, 0.0, 0.0, 15.0);
  ActuatorCommand cmd;
  cmd.steering_rad = 0.05;
  cmd.torque_nm.fill(60.0);
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      car.step(cmd, 1e-3);
      const VehicleState truth = car.truth();
      sensors.push(truth.t_s, truth);
      estimator.update(sensors.output());
    }
    benchmark::DoNotOptimize(estimator.estimate().x_m);
  }
  state.counters["realtime_x"] = benchmark::Counter(
      static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CarWithEstimator)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
