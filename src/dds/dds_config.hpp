#pragma once
// Where a process's DDS entities live: the domain (ROS 2's ROS_DOMAIN_ID) and the prefix of its
// topic names. Values only; the edge reads the environment and hands its value to domainIdOf.
#include <string>

namespace codrive::dds {

struct DdsConfig {
  int domain_id = 0;                     ///< DDS domain; ROS_DOMAIN_ID's value (domainIdOf), else 0
  std::string topic_prefix = "codrive/";  ///< topic "state" is "rt/" + prefix + "state" on the wire
};

/// The domain ROS_DOMAIN_ID's value names, as ROS 2 reads it: 0 when unset (nullptr) or empty.
/// Throws InputError for anything but a whole number in [0, 232] (the ids a DDS port mapping
/// allows: ROS 2's limit on Linux).
int domainIdOf(const char* ros_domain_id);

/// The configuration with the domain of ROS_DOMAIN_ID's value and the default prefix.
DdsConfig ddsConfigOf(const char* ros_domain_id);

}  // namespace codrive::dds
