#pragma once
// What a closed loop drives: the four-wheel car or the planning model itself.
#include <string>

namespace codrive::sim {

enum class PlantKind { kCar, kModel };

/// The name the command line and summary.json (plant.kind) use.
inline const char* toString(PlantKind p) { return p == PlantKind::kCar ? "car" : "model"; }

}  // namespace codrive::sim
