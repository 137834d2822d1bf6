#pragma once
// The share of the planning model's usable grip (the vehicle file's friction_ellipse.lambda_1)
// each stack's TRO and MPC-Curv plan with (config/mpc.yaml, planning_grip:). The model is
// identified from one car; a stack that drives another needs a margin, and how much depends on
// how well its low-level controller hides the difference: each stack's share is chosen by study
// (codrive study), not by hand.
#include <limits>
#include <string>

#include "model/vehicle_params.hpp"

namespace codrive::planning {

/// No values of its own (NaN until loadPlanningGrip): the shares are the file's.
struct PlanningGrip {
  double full_1 = std::numeric_limits<double>::quiet_NaN();      ///< the full stack's share
  double baseline_1 = std::numeric_limits<double>::quiet_NaN();  ///< the paper's baseline's share
  /// The share of `stack` ("full" or "baseline"; std::invalid_argument otherwise).
  double forStack(const std::string& stack) const;
};

/// Reads the planning_grip: section of an MPC settings file (strict, like the others).
PlanningGrip loadPlanningGrip(const std::string& path);

/// The planning model a stack plans with: lambda scaled by the stack's share.
model::VehicleParams withPlanningGrip(model::VehicleParams p, double share_1);

}  // namespace codrive::planning
