#pragma once
// The share of the planning model's usable grip (the vehicle file's friction_ellipse.lambda_1) a
// stack's TRO and MPC-Curv plan with (config/stacks.yaml, planning_grip_1). The model is
// identified from one car; a stack that drives another needs a margin, and how much depends on
// how well its low-level controller hides the difference: each stack's share is chosen by study
// (codrive study), not by hand.
#include "model/vehicle_params.hpp"

namespace codrive::planning {

/// The planning model a stack plans with: lambda scaled by the stack's share.
model::VehicleParams withPlanningGrip(model::VehicleParams p, double share_1);

}  // namespace codrive::planning
