#pragma once
// The shipped vehicle (config/vehicle.yaml): the car the command line plans for, so a test
// checks the planning model, TRO and MPC-Curv on the car codrive actually runs. The parameter
// structs have no defaults of their own.
#include <string>

#include "model/vehicle_params.hpp"

namespace codrive::testing {

inline std::string bundledFile(const std::string& relative) { return std::string(CODRIVE_DATA_DIR) + "/" + relative; }

inline const model::VehicleParams& bundledVehicle() {
  static const model::VehicleParams p = model::loadVehicleParams(bundledFile("config/vehicle.yaml"));
  return p;
}

}  // namespace codrive::testing
