#pragma once
// ActuatorsMessage <-> codrive_msgs/msg/Actuators on rt/codrive/actuators (commands): what the
// car's actuators are to do, stamped with the torque command's time.
#include "codrive_msgs/msg/Actuators.h"
#include "dds/dds_type.hpp"
#include "loop/car_messages.hpp"

namespace codrive::dds {

template <>
struct DdsType<sim::ActuatorsMessage> {
  using type = codrive_msgs_msg_dds__Actuators_;
  struct Scratch {};
  static constexpr const char* kTopic = "actuators";
  static constexpr Qos kQos = Qos::kCommands;
  static const dds_topic_descriptor_t* descriptor() { return &codrive_msgs_msg_dds__Actuators__desc; }
  static void toDds(const sim::ActuatorsMessage& value, const StampClock& clock, Scratch& scratch, type& out);
  static bool fromDds(const type& in, const StampClock& clock, sim::ActuatorsMessage& out);
};

}  // namespace codrive::dds
