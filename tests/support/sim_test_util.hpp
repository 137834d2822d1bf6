#pragma once
// The bundled vehicle file, shared by the simulator tests.
#include <string>

#include "sim/car/car_params.hpp"

namespace codrive::sim::test {

/// A file of the repository (config/..., data/...).
inline std::string dataPath(const std::string& relative) { return std::string(CODRIVE_DATA_DIR) + "/" + relative; }
inline std::string vehiclePath() { return std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml"; }
inline const CarParams& defaultCar() {
  static const CarParams params = loadCarParams(vehiclePath());
  return params;
}

}  // namespace codrive::sim::test
