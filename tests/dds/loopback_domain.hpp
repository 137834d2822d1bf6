#pragma once
// DDS for a test on one machine: Cyclone on the loopback interface, discovery by unicast to
// 127.0.0.1 (lo has no multicast), and a domain and topic prefix of the test process's own, so
// tests running in parallel do not meet. Set before the first participant of the process.
#include <stdlib.h>  // setenv
#include <unistd.h>  // getpid

#include <string>

#include "dds/dds_config.hpp"

namespace codrive::test {

inline dds::DdsConfig loopbackDds() {
  static const bool configured = [] {
    ::setenv("CYCLONEDDS_URI",
             "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
             "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
             "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>",
             1);
    return true;
  }();
  (void)configured;
  dds::DdsConfig config;
  config.domain_id = 100 + static_cast<int>(::getpid() % 100);
  config.topic_prefix = "codrive_test_" + std::to_string(::getpid()) + "/";
  return config;
}

}  // namespace codrive::test
