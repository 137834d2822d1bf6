#pragma once
// The shipped low-level control tuning (config/llc.yaml) and the bundled car as the controllers
// see it: what the closed loop runs. The gain and vehicle structs have no values of their own.
#include "control/llc_config.hpp"
#include "control/llc_vehicle.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::testing {

inline const control::LlcConfig& bundledLlcConfig() {
  static const control::LlcConfig c = control::loadLlcConfig(bundledFile("config/llc.yaml"));
  return c;
}

inline control::LlcVehicle bundledLlcVehicle() { return control::llcVehicleFrom(bundledVehicle()); }

}  // namespace codrive::testing
