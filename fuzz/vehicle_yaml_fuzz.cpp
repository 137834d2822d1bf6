// Vehicle file: the planning model's sections and the simulator's sim: section of one file.
#include "fuzz_input.hpp"
#include "model/vehicle_params.hpp"
#include "sim/car/car_params.hpp"

namespace {
void run(const std::string& path) {
  codrive::model::loadVehicleParams(path);
  codrive::sim::loadCarParams(path);
}
}  // namespace

CODRIVE_FUZZ_FILE("vehicle.yaml", run)
