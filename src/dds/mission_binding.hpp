#pragma once
// The mission's messages: MissionCommandMessage <-> codrive_msgs/msg/MissionCommand on
// rt/codrive/mission (commands), MissionStateMessage <-> codrive_msgs/msg/MissionState on
// rt/codrive/mission_state (latched: a late reader gets the current state).
#include "codrive_msgs/msg/MissionCommand.h"
#include "codrive_msgs/msg/MissionState.h"
#include "dds/dds_type.hpp"
#include "loop/car_messages.hpp"

namespace codrive::dds {

template <>
struct DdsType<sim::MissionCommandMessage> {
  using type = codrive_msgs_msg_dds__MissionCommand_;
  struct Scratch {};
  static constexpr const char* kTopic = "mission";
  static constexpr Qos kQos = Qos::kCommands;
  static const dds_topic_descriptor_t* descriptor() { return &codrive_msgs_msg_dds__MissionCommand__desc; }
  static void toDds(const sim::MissionCommandMessage& value, const StampClock& clock, Scratch& scratch, type& out);
  static bool fromDds(const type& in, const StampClock& clock, sim::MissionCommandMessage& out);
};

template <>
struct DdsType<sim::MissionStateMessage> {
  using type = codrive_msgs_msg_dds__MissionState_;
  struct Scratch {};
  static constexpr const char* kTopic = "mission_state";
  static constexpr Qos kQos = Qos::kLatched;
  static const dds_topic_descriptor_t* descriptor() { return &codrive_msgs_msg_dds__MissionState__desc; }
  static void toDds(const sim::MissionStateMessage& value, const StampClock& clock, Scratch& scratch, type& out);
  static bool fromDds(const type& in, const StampClock& clock, sim::MissionStateMessage& out);
};

}  // namespace codrive::dds
