#pragma once
// What a stack makes of the shared settings, for every loop that runs it (simulated or on the
// wall clock): its LLC, the LLC settings with its aids, its grip correction, its MPC settings.
#include <memory>

#include "control/llc_config.hpp"
#include "control/llc_vehicle.hpp"
#include "control/low_level_controller.hpp"
#include "loop/race_setup.hpp"
#include "planning/mpc_start.hpp"

namespace codrive::sim {

/// The stack's LLC. The baseline holds each first input for one MPC period and plans from the
/// state predicted from the estimate's stamp to when the plan acts; the full LLC up-samples and
/// shifts the targets instead.
std::unique_ptr<control::LowLevelController> stackLlc(const StackSpec& stack, const control::LlcConfig& config,
                                                      const control::LlcVehicle& nominal, double mpc_period_s);
/// codrive's aids beyond the paper in the LLC, as the stack has them.
control::LlcConfig withStackAids(control::LlcConfig config, const StackAids& aids);
/// The grip correction is an aid: the paper's stacks plan with the model as it is.
planning::GripCorrectionSettings stackGrip(const RaceSetup& race);
/// MPC-Curv's settings for the stack (with or without M_tv).
planning::MpcSettings stackMpc(const RaceSetup& race);
/// The baseline's MPC plans from the state predicted to when its plan acts.
planning::LatencyPrediction stackLatency(const RaceSetup& race);

}  // namespace codrive::sim
