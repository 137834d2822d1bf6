#include "car_process.hpp"

#include <csignal>
#include <cstdlib>
#include <thread>

namespace codrive::app {
namespace {

std::function<void()> stop_on_signal;  // the handler's only state: set and cleared on the main thread

extern "C" void onStopSignal(int) {
  if (stop_on_signal) stop_on_signal();  // WallClockExecutor::stop only stores an atomic flag
}

}  // namespace

void addDdsOptions(CLI::App* sub, CarProcessOptions& o) {
  sub->add_option("--domain", o.domain_id, "DDS domain (default: ROS_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  sub->add_option("--topic-prefix", o.topic_prefix, "topics are rt/<prefix><name>, e.g. rt/codrive/state")
      ->capture_default_str();
}

void addCarProcessOptions(CLI::App* sub, CarProcessOptions& o) {
  addDdsOptions(sub, o);
  sub->add_option("--rt-priority", o.fifo_priority,
                  "SCHED_FIFO priority of the component threads (1-99; needs CAP_SYS_NICE; 0: normal)")
      ->check(CLI::Range(0, 99));
  sub->add_option("--cpus", o.cpus, "pin the component threads in turn to these CPUs");
  sub->add_option("--max-time", o.max_time_s, "end after this many seconds of wall time")->check(CLI::Range(0.0, 1e6));
}

dds::DdsConfig ddsConfigOf(const CarProcessOptions& o) {
  dds::DdsConfig c = dds::ddsConfigOf(std::getenv("ROS_DOMAIN_ID"));
  if (o.domain_id >= 0) c.domain_id = o.domain_id;
  c.topic_prefix = o.topic_prefix;
  return c;
}

rt::ThreadSettings threadSettingsOf(const CarProcessOptions& o) {
  rt::ThreadSettings s;
  s.fifo_priority = o.fifo_priority;
  s.cpus = o.cpus;
  return s;
}

StopOnSignal::StopOnSignal(std::function<void()> stop) {
  stop_on_signal = std::move(stop);
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

StopOnSignal::~StopOnSignal() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  stop_on_signal = nullptr;
}

sim::LinkLatency linkLatencyOf(const std::string& name, const dds::LatencySummary& l) {
  return {name, l.count, l.p50_s, l.p99_s, l.max_s};
}

}  // namespace codrive::app
