#pragma once
// The DDS entities behind a sender and a subscription: a topic of a participant, a writer or
// reader on it with a QoS profile. Kept out of the templates, which only add the types.
#include <string_view>

#include <dds/dds.h>

#include "dds/entity.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"

namespace codrive::dds {

/// The topic named participant.topicName(name) of the descriptor's type.
Entity createTopic(const Participant& participant, const dds_topic_descriptor_t* descriptor, std::string_view name);
Entity createWriter(const Participant& participant, const Entity& topic, Qos qos);
/// The listener is copied: the caller may delete it once this returns.
Entity createReader(const Participant& participant, const Entity& topic, Qos qos, const dds_listener_t* listener);

}  // namespace codrive::dds
