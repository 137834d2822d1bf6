#include "planning/planning_grip.hpp"

namespace codrive::planning {

model::VehicleParams withPlanningGrip(model::VehicleParams p, double share_1) {
  p.ellipse_lambda *= share_1;
  return p;
}

}  // namespace codrive::planning
