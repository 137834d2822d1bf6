// The other process of the two-process loopback test (dds_loopback_test.cpp): publishes COUNT
// estimates at 1 kHz on DOMAIN with PREFIX once a reader has matched, each numbered as the test
// checks them. Exit status 0 when sent, 2 when no reader came within 10 s, 3 on an error.
// Cyclone's configuration (CYCLONEDDS_URI) comes from the test, through the environment.
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>

#include "dds/dds_sender.hpp"
#include "dds/participant.hpp"
#include "dds/state_binding.hpp"
#include "peer_estimates.hpp"

int main(int argc, char** argv) {
  using namespace codrive;
  if (argc != 4) {
    std::fprintf(stderr, "usage: dds_peer DOMAIN PREFIX COUNT\n");
    return 3;
  }
  try {
    dds::DdsConfig config;
    config.domain_id = std::stoi(argv[1]);
    config.topic_prefix = argv[2];
    const int count = std::stoi(argv[3]);
    const dds::Participant participant(config);
    const dds::StampClock clock;
    dds::DdsSender<VehicleState> sender(participant, clock);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (sender.matchedReaders() == 0) {
      if (std::chrono::steady_clock::now() > deadline) return 2;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < count; ++k) {
      std::this_thread::sleep_until(start + std::chrono::milliseconds(k));
      const double t_s = clock.now_s();
      sender.send(t_s, test::estimateNumber(k, t_s - test::kEstimateAge_s));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the last samples on their way
    return sender.failedCount() == 0 ? 0 : 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_peer: %s\n", e.what());
    return 3;
  }
}
