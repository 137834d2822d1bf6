#include "dds/mission_binding.hpp"

#include <cstdint>

#include "dds/header_fields.hpp"

namespace codrive::dds {

namespace {
using sim::MissionCommand;
using sim::MissionState;
static_assert(codrive_msgs_msg_dds__MissionCommand_Constants_GO == static_cast<int>(MissionCommand::kGo));
static_assert(codrive_msgs_msg_dds__MissionCommand_Constants_STOP == static_cast<int>(MissionCommand::kStop));
static_assert(codrive_msgs_msg_dds__MissionState_Constants_READY == static_cast<int>(MissionState::kReady));
static_assert(codrive_msgs_msg_dds__MissionState_Constants_DRIVING == static_cast<int>(MissionState::kDriving));
static_assert(codrive_msgs_msg_dds__MissionState_Constants_FINISHED == static_cast<int>(MissionState::kFinished));
static_assert(codrive_msgs_msg_dds__MissionState_Constants_EMERGENCY == static_cast<int>(MissionState::kEmergency));
}  // namespace

void DdsType<sim::MissionCommandMessage>::toDds(const sim::MissionCommandMessage& value, const StampClock& clock,
                                                Scratch&, type& out) {
  setHeader(out.header, clock, value.t_s, "");
  out.command = static_cast<std::uint8_t>(value.command);
}

bool DdsType<sim::MissionCommandMessage>::fromDds(const type& in, const StampClock& clock,
                                                  sim::MissionCommandMessage& out) {
  if (!validTime(in.header.stamp) || in.command < codrive_msgs_msg_dds__MissionCommand_Constants_GO ||
      in.command > codrive_msgs_msg_dds__MissionCommand_Constants_STOP)
    return false;
  out.t_s = localTimeOf(in.header.stamp, clock);
  out.command = static_cast<MissionCommand>(in.command);
  return true;
}

void DdsType<sim::MissionStateMessage>::toDds(const sim::MissionStateMessage& value, const StampClock& clock,
                                              Scratch&, type& out) {
  setHeader(out.header, clock, value.t_s, "");
  out.state = static_cast<std::uint8_t>(value.state);
  out.cause = const_cast<char*>(value.cause.c_str());  // dds_write only reads it
  out.laps_completed = value.laps;
}

bool DdsType<sim::MissionStateMessage>::fromDds(const type& in, const StampClock& clock,
                                                sim::MissionStateMessage& out) {
  if (!validTime(in.header.stamp) || in.state < codrive_msgs_msg_dds__MissionState_Constants_READY ||
      in.state > codrive_msgs_msg_dds__MissionState_Constants_EMERGENCY)
    return false;
  out.t_s = localTimeOf(in.header.stamp, clock);
  out.state = static_cast<MissionState>(in.state);
  out.cause.assign(in.cause ? in.cause : "");
  out.laps = in.laps_completed;
  return true;
}

}  // namespace codrive::dds
