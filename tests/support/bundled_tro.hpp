#pragma once
// The shipped TRO tuning (config/tro.yaml): what the command line optimises with. TroSettings
// has no values of its own for what the file holds.
#include "planning/tro_settings.hpp"
#include "support/bundled_vehicle.hpp"

namespace codrive::testing {

inline const planning::TroSettings& bundledTro() {
  static const planning::TroSettings s = planning::loadTroSettings(bundledFile("config/tro.yaml"));
  return s;
}

}  // namespace codrive::testing
