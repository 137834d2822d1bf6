// Wall time of identifying the bundled car as `codrive identify` does by default (estimator in
// the loop, seed 1): the manoeuvres driven on the four-wheel plant, and the fit on their logs
// alone, on one and on two threads.
#include <benchmark/benchmark.h>

#include <string>

#include "identify/car_plant.hpp"
#include "identify/identify.hpp"
#include "model/vehicle_params.hpp"
#include "sim/car/car_params.hpp"

namespace {

using namespace codrive;

const std::string kVehicle = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";

identify::ManeuverLogs driveBundled() {
  const model::VehicleParams base = model::loadVehicleParams(kVehicle);
  const sim::CarParams car = sim::loadCarParams(kVehicle);
  identify::CarPlant plant(car, {base.wheel_radius_m, base.track_width_m}, identify::EstimatorSetup{});
  return identify::driveIdentificationManeuvers(plant);
}

void BM_DriveManeuvers(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(driveBundled());
}
BENCHMARK(BM_DriveManeuvers)->Unit(benchmark::kMillisecond);

void BM_FitBundled(benchmark::State& state) {
  const model::VehicleParams base = model::loadVehicleParams(kVehicle);
  const identify::ManeuverLogs logs = driveBundled();
  identify::FitSettings settings;
  settings.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(identify::identifyPlanningModel(logs.fit, logs.validation, base, settings));
}
BENCHMARK(BM_FitBundled)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
