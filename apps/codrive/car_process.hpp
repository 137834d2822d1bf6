#pragma once
// What `codrive drive` and `codrive plant serve` share: the DDS domain and topic prefix, the
// threads' priority and CPUs, the end on SIGINT or SIGTERM, and their summary.json.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "dds/dds_config.hpp"
#include "dds/latency_stats.hpp"
#include "loop/run_summary.hpp"
#include "realtime/wall_clock_executor.hpp"

namespace codrive::app {

struct CarProcessOptions {
  int domain_id = -1;  ///< -1: ROS_DOMAIN_ID's (0 when unset)
  std::string topic_prefix = "codrive/";
  int fifo_priority = 0;
  std::vector<int> cpus;
  double max_time_s = 0.0;  ///< 0: the command's own limit
};

void addCarProcessOptions(CLI::App* sub, CarProcessOptions& o);
/// --domain and --topic-prefix only (a command that only sends a message).
void addDdsOptions(CLI::App* sub, CarProcessOptions& o);
dds::DdsConfig ddsConfigOf(const CarProcessOptions& o);
rt::ThreadSettings threadSettingsOf(const CarProcessOptions& o);

/// Calls stop (once) on SIGINT or SIGTERM while the guard lives.
class StopOnSignal {
 public:
  explicit StopOnSignal(std::function<void()> stop);
  ~StopOnSignal();
};

/// A subscription's latencies as summary.json's.
sim::LinkLatency linkLatencyOf(const std::string& name, const dds::LatencySummary& latency);

}  // namespace codrive::app
