#include "dds/participant.hpp"

namespace codrive::dds {

Participant::Participant(const DdsConfig& config)
    : config_(config),
      participant_(config.domain_id < 0
                       ? DDS_RETCODE_BAD_PARAMETER
                       : dds_create_participant(static_cast<dds_domainid_t>(config.domain_id), nullptr, nullptr),
                   "participant in domain " + std::to_string(config.domain_id)) {}

std::string Participant::topicName(std::string_view name) const {
  std::string topic = "rt/";
  topic += config_.topic_prefix;
  topic += name;
  return topic;
}

}  // namespace codrive::dds
