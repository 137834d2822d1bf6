#pragma once
// A process's presence in a DDS domain: the participant its topics, writers and readers belong
// to. Discovery and the transport follow Cyclone's configuration (CYCLONEDDS_URI, read by Cyclone
// itself: docs/deployment.md gives the one for a single machine).
#include <string>
#include <string_view>

#include <dds/dds.h>

#include "dds/dds_config.hpp"
#include "dds/entity.hpp"

namespace codrive::dds {

class Participant {
 public:
  /// Joins config.domain_id; throws std::runtime_error when Cyclone cannot (a bad domain id or
  /// configuration).
  explicit Participant(const DdsConfig& config = {});

  dds_entity_t handle() const { return participant_.get(); }
  const DdsConfig& config() const { return config_; }
  /// The topic name on the wire: "rt/" (ROS 2's prefix of topics) + the prefix + name, so
  /// "state" is rt/codrive/state, which ROS 2 lists as /codrive/state.
  std::string topicName(std::string_view name) const;

 private:
  DdsConfig config_;
  Entity participant_;
};

}  // namespace codrive::dds
