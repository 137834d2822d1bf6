#include "dds/targets_binding.hpp"

#include <cstdint>

#include "dds/header_fields.hpp"

namespace codrive::dds {

namespace {

using sim::TakeOver;
static_assert(codrive_msgs_msg_dds__Targets_Constants_CAUSE_NONE == static_cast<int>(TakeOver::kNone));
static_assert(codrive_msgs_msg_dds__Targets_Constants_CAUSE_MPC_FAILURES == static_cast<int>(TakeOver::kMpcFailures));
static_assert(codrive_msgs_msg_dds__Targets_Constants_CAUSE_PLAN_LEAVES_TRACK ==
              static_cast<int>(TakeOver::kPlanLeavesTrack));
static_assert(codrive_msgs_msg_dds__Targets_Constants_CAUSE_NON_FINITE_ESTIMATE ==
              static_cast<int>(TakeOver::kNonFiniteEstimate));
static_assert(codrive_msgs_msg_dds__Targets_Constants_CAUSE_NO_PLAN == static_cast<int>(TakeOver::kNoPlan));
static_assert(codrive_msgs_msg_dds__Targets_Constants_CAUSE_STALE_ESTIMATE ==
              static_cast<int>(TakeOver::kStaleEstimate));
static_assert(codrive_msgs_msg_dds__Targets_Constants_CAUSE_ESTIMATE_JUMP == static_cast<int>(TakeOver::kEstimateJump));
static_assert(codrive_msgs_msg_dds__Targets_Constants_CAUSE_DEPARTS_FROM_PLAN ==
              static_cast<int>(TakeOver::kDepartsFromPlan));
static_assert(codrive_msgs_msg_dds__Targets_Constants_CAUSE_EMERGENCY_STOP ==
              static_cast<int>(TakeOver::kEmergencyStop));
static_assert(codrive_msgs_msg_dds__Targets_Constants_CAUSE_MISSION_FINISHED ==
              static_cast<int>(TakeOver::kMissionFinished));
constexpr int kLastTakeOver = codrive_msgs_msg_dds__Targets_Constants_CAUSE_MISSION_FINISHED;

/// The sequence shows the vector's elements, without a copy and without Cyclone's freeing them.
void showTargets(const std::vector<double>& values, dds_sequence_double& out) {
  out._maximum = out._length = static_cast<std::uint32_t>(values.size());
  out._buffer = const_cast<double*>(values.data());  // dds_write only reads it
  out._release = false;
}

void assignTargets(const dds_sequence_double& in, std::vector<double>& out) {
  out.assign(in._buffer, in._buffer + in._length);
}

}  // namespace

void DdsType<sim::TargetsMessage>::toDds(const sim::TargetsMessage& value, const StampClock& clock,
                                         Scratch& scratch, type& out) {
  setHeader(out.header, clock, value.t_s, "");
  out.emergency = value.emergency;
  out.cause = static_cast<std::uint8_t>(value.cause);
  out.computation_time_s = value.computation_time_s;
  const TargetTrajectory& targets = value.targets;
  scratch.t_rel_s.resize(targets.t_s.size());
  for (std::size_t i = 0; i < targets.t_s.size(); ++i) scratch.t_rel_s[i] = targets.t_s[i] - value.t_s;
  showTargets(scratch.t_rel_s, out.t_rel_s);
  showTargets(targets.ax_mps2, out.ax_mps2);
  showTargets(targets.vx_mps, out.vx_mps);
  showTargets(targets.r_radps, out.r_radps);
  showTargets(targets.delta_rad, out.delta_rad);
  showTargets(targets.ddelta_radps, out.ddelta_radps);
  showTargets(targets.fm_n, out.fm_n);
  showTargets(targets.mtv_nm, out.mtv_nm);
}

bool DdsType<sim::TargetsMessage>::fromDds(const type& in, const StampClock& clock, sim::TargetsMessage& out) {
  const std::uint32_t n = in.t_rel_s._length;
  for (const dds_sequence_double* s : {&in.ax_mps2, &in.vx_mps, &in.r_radps, &in.delta_rad, &in.ddelta_radps,
                                       &in.fm_n, &in.mtv_nm})
    if (s->_length != n) return false;  // TargetTrajectory: all vectors of one length
  if (!validTime(in.header.stamp) || in.cause > kLastTakeOver) return false;
  out.t_s = localTimeOf(in.header.stamp, clock);
  out.emergency = in.emergency;
  out.cause = static_cast<sim::TakeOver>(in.cause);
  out.computation_time_s = in.computation_time_s;
  TargetTrajectory& targets = out.targets;
  targets.t_s.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) targets.t_s[i] = out.t_s + in.t_rel_s._buffer[i];
  assignTargets(in.ax_mps2, targets.ax_mps2);
  assignTargets(in.vx_mps, targets.vx_mps);
  assignTargets(in.r_radps, targets.r_radps);
  assignTargets(in.delta_rad, targets.delta_rad);
  assignTargets(in.ddelta_radps, targets.ddelta_radps);
  assignTargets(in.fm_n, targets.fm_n);
  assignTargets(in.mtv_nm, targets.mtv_nm);
  return true;
}

}  // namespace codrive::dds
