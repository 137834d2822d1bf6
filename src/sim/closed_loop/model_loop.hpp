#pragma once
// The idealised closed loop: MPC-Curv drives its own planning model (no mismatch, MPC inputs
// applied directly, no LLC). The plant is the bicycle model in the plane, which is the
// curvilinear model with zero curvature (s -> X, n -> Y, mu -> psi).
#include "sim/closed_loop/loop_options.hpp"
#include "sim/closed_loop/race_setup.hpp"
#include "sim/closed_loop/run_summary.hpp"

namespace codrive::sim {

RunSummary runOnModel(const RaceSetup& race, const LoopOptions& options);

}  // namespace codrive::sim
