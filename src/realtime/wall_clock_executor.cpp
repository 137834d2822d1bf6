#include "realtime/wall_clock_executor.hpp"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace codrive::rt {

struct WallClockExecutor::Entry {
  sim::Component* component;
  std::string name;
  std::uint64_t ticks = 0, misses = 0;
  /// 1 us bins up to 100 ms
  core::DurationHistogram lateness{1e-6, 100000}, compute{1e-6, 100000};
};

struct WallClockExecutor::Group {
  std::int64_t period_ns = 0;
  Overrun overrun = Overrun::kSkip;
  std::vector<Entry> entries;
  std::vector<sim::Observer*> observers;
};

namespace {

timespec timespecOf(std::int64_t ns) {
  return timespec{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
}

}  // namespace

std::int64_t monotonicNow_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000000000 + now.tv_nsec;
}

WallClockExecutor::WallClockExecutor(ThreadSettings settings) : settings_(std::move(settings)) {}

WallClockExecutor::~WallClockExecutor() = default;

WallClockExecutor::Group& WallClockExecutor::groupOf(double period_s) {
  if (!(period_s > 0.0)) throw std::invalid_argument("WallClockExecutor: a period must be positive");
  const auto period_ns = static_cast<std::int64_t>(std::llround(period_s * 1e9));
  for (const auto& g : groups_)
    if (g->period_ns == period_ns) return *g;
  groups_.push_back(std::make_unique<Group>(Group{period_ns, Overrun::kSkip, {}, {}}));
  return *groups_.back();
}

void WallClockExecutor::add(sim::Component& component, double period_s, std::string name, Overrun overrun) {
  Entry entry;
  entry.component = &component;
  entry.name = std::move(name);
  Group& group = groupOf(period_s);
  group.entries.push_back(std::move(entry));
  if (overrun == Overrun::kCatchUp) group.overrun = Overrun::kCatchUp;
}

void WallClockExecutor::observe(sim::Observer& observer, double period_s) {
  groupOf(period_s).observers.push_back(&observer);
}

Epoch Epoch::now() {
  timespec mono{}, real{};
  clock_gettime(CLOCK_MONOTONIC, &mono);
  clock_gettime(CLOCK_REALTIME, &real);
  return {static_cast<std::int64_t>(mono.tv_sec) * 1000000000 + mono.tv_nsec,
          static_cast<std::int64_t>(real.tv_sec) * 1000000000 + real.tv_nsec};
}

double WallClockExecutor::run(double max_duration_s, std::int64_t epoch_monotonic_ns) {
  start_ns_ = monotonicNow_ns() + 20000000;  // 20 ms for the threads to start and settle
  epoch_ns_ = epoch_monotonic_ns > 0 ? epoch_monotonic_ns : start_ns_;
  end_ns_ = start_ns_ + static_cast<std::int64_t>(std::min(max_duration_s, 1e7) * 1e9);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < groups_.size(); ++i) threads.emplace_back([this, i] { runGroup(*groups_[i], i); });
  for (std::thread& t : threads) t.join();
  return 1e-9 * static_cast<double>(std::min(monotonicNow_ns(), end_ns_) - epoch_ns_);
}

void WallClockExecutor::note(std::string text) {
  std::lock_guard<std::mutex> lock(notes_mutex_);
  notes_.push_back(std::move(text));
}

void WallClockExecutor::applyThreadSettings(std::size_t index) {
  if (settings_.fifo_priority > 0) {
    sched_param param{};
    param.sched_priority = settings_.fifo_priority;
    if (const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param))
      note("SCHED_FIFO priority " + std::to_string(settings_.fifo_priority) + " not granted (" + std::strerror(err) +
           "): the normal scheduler runs the threads");
  }
  if (!settings_.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(settings_.cpus[index % settings_.cpus.size()], &set);
    if (const int err = pthread_setaffinity_np(pthread_self(), sizeof(set), &set))
      note("CPU affinity not granted (" + std::string(std::strerror(err)) + ")");
  }
}

void WallClockExecutor::runGroup(Group& group, std::size_t index) {
  applyThreadSettings(index);
  const std::int64_t period = group.period_ns;
  const std::int64_t first_k = (start_ns_ - epoch_ns_ + period - 1) / period;
  const std::int64_t end_k = (end_ns_ - epoch_ns_) / period;
  for (std::int64_t k = first_k; k <= end_k && !stop_.load(std::memory_order_relaxed);) {
    const std::int64_t release = epoch_ns_ + k * period;
    const timespec wake = timespecOf(release);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
    }
    const double t_s = 1e-9 * static_cast<double>(k * period);
    const std::int64_t deadline = release + period;
    for (Entry& e : group.entries) {
      const std::int64_t start = monotonicNow_ns();
      e.component->step(t_s);
      const std::int64_t end = monotonicNow_ns();
      e.lateness.record(1e-9 * static_cast<double>(start - release));
      e.compute.record(1e-9 * static_cast<double>(end - start));
      ++e.ticks;
      if (end > deadline) ++e.misses;
    }
    for (sim::Observer* o : group.observers)
      if (o->observe(t_s + 1e-9 * static_cast<double>(period))) stop_.store(true);
    // the next release; one a whole period gone is skipped (a miss of every component)
    std::int64_t next = k + 1;
    const std::int64_t behind = (monotonicNow_ns() - epoch_ns_) / period;
    if (group.overrun == Overrun::kSkip && behind > next) {
      for (Entry& e : group.entries) e.misses += static_cast<std::uint64_t>(behind - next);
      next = behind;
    }
    k = next;
  }
  stop_.store(true);  // one rate ending (its time is up, or an observer) ends them all
}

std::vector<ComponentTiming> WallClockExecutor::timings() const {
  std::vector<ComponentTiming> out;
  for (const auto& g : groups_)
    for (const Entry& e : g->entries)
      out.push_back({e.name, 1e-9 * static_cast<double>(g->period_ns), e.ticks, e.misses, e.lateness.summary(),
                     e.compute.summary()});
  return out;
}

}  // namespace codrive::rt
