#include "dds/endpoints.hpp"

#include <string>

namespace codrive::dds {

namespace {
std::string topicText(const Entity& topic) {
  char name[256] = "";
  (void)dds_get_name(topic.get(), name, sizeof name);
  return name;
}
}  // namespace

Entity createTopic(const Participant& participant, const dds_topic_descriptor_t* descriptor, std::string_view name) {
  const std::string topic = participant.topicName(name);
  return Entity(dds_create_topic(participant.handle(), descriptor, topic.c_str(), nullptr, nullptr),
                "topic " + topic + " of type " + descriptor->m_typename);
}

Entity createWriter(const Participant& participant, const Entity& topic, Qos qos) {
  const QosPtr policies = makeQos(qos);
  return Entity(dds_create_writer(participant.handle(), topic.get(), policies.get(), nullptr),
                std::string("writer (") + toString(qos) + ") on " + topicText(topic));
}

Entity createReader(const Participant& participant, const Entity& topic, Qos qos, const dds_listener_t* listener) {
  const QosPtr policies = makeQos(qos);
  return Entity(dds_create_reader(participant.handle(), topic.get(), policies.get(), listener),
                std::string("reader (") + toString(qos) + ") on " + topicText(topic));
}

}  // namespace codrive::dds
