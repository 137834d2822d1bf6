#include "dds/dds_config.hpp"

#include <string>

#include "core/error.hpp"

namespace codrive::dds {

namespace {
constexpr int kMaxDomainId = 232;
}

int domainIdOf(const char* ros_domain_id) {
  if (ros_domain_id == nullptr || *ros_domain_id == '\0') return 0;
  int value = 0;
  for (const char* c = ros_domain_id; *c; ++c) {
    const bool digit = *c >= '0' && *c <= '9';
    if (digit) value = value * 10 + (*c - '0');
    if (!digit || value > kMaxDomainId)  // checked per digit: no overflow on long input
      throw InputError("", 0, std::string("ROS_DOMAIN_ID=") + ros_domain_id +
                                  ": not a domain id (a whole number from 0 to 232)");
  }
  return value;
}

DdsConfig ddsConfigOf(const char* ros_domain_id) {
  DdsConfig config;
  config.domain_id = domainIdOf(ros_domain_id);
  return config;
}

}  // namespace codrive::dds
