#include "loop/stack_parts.hpp"

#include "control/baseline_llc.hpp"
#include "control/llc.hpp"

namespace codrive::sim {

std::unique_ptr<control::LowLevelController> stackLlc(const StackSpec& stack, const control::LlcConfig& config,
                                                      const control::LlcVehicle& nominal, double mpc_period_s) {
  if (stack.baseline_llc) return std::make_unique<control::BaselineLlc>(config.baseline, nominal, mpc_period_s);
  return std::make_unique<control::Llc>(config.full, nominal);
}

control::LlcConfig withStackAids(control::LlcConfig config, const StackAids& aids) {
  config.full.adaptive_shift = aids.adaptive_delay_shift;
  config.full.yaw_schedule.enabled = aids.yaw_gain_schedule;
  return config;
}

planning::GripCorrectionSettings stackGrip(const RaceSetup& race) {
  const StackAids& aids = race.stack.aids;
  planning::GripCorrectionSettings grip = race.grip;
  grip.braking.enabled = grip.braking.enabled && aids.grip_observer;
  grip.lateral.enabled = grip.lateral.enabled && aids.grip_observer;
  grip.tyre.enabled = grip.tyre.enabled && aids.grip_observer;
  if (aids.cautious_start) grip.lateral.start_factor_1 = grip.cautious_start_factor_1;
  return grip;
}

planning::MpcSettings stackMpc(const RaceSetup& race) {
  planning::MpcSettings mpc = race.mpc;
  mpc.torque_vectoring = race.stack.torque_vectoring;
  return mpc;
}

planning::LatencyPrediction stackLatency(const RaceSetup& race) {
  planning::LatencyPrediction latency;
  latency.predict = race.stack.baseline_llc;
  latency.computation_s = race.mpc.computation_delay_s;
  return latency;
}

}  // namespace codrive::sim
