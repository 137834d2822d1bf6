#pragma once
// The closed loop's components on the wall clock: one thread per rate (the components of one
// period share it and step in the order added, as on the simulated executor), each released on
// absolute deadlines k * period after a common epoch with clock_nanosleep, so a late tick never
// shifts the ones after it. A component gets step(t) with its release time t in seconds since the
// epoch (its messages are stamped on that clock); observers of a rate run after its components.
//
// Deadline accounting per component: a tick misses when its step ends after the next release; a
// thread that falls a whole period behind skips the releases it missed (each a miss) instead of
// running them back to back, as a controller should (a late command is no use). A simulated
// plant catches up instead (Overrun::kCatchUp): its physics must cover every period of wall
// time, or its stamps would run ahead of its motion. Lateness is the step's start after its
// release.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/duration_histogram.hpp"
#include "loop/executor.hpp"

namespace codrive::rt {

struct ThreadSettings {
  int fifo_priority = 0;  ///< SCHED_FIFO priority of every thread (1..99; 0: the normal scheduler)
  std::vector<int> cpus;  ///< the threads are pinned in turn to these CPUs (empty: not pinned)
};

struct ComponentTiming {
  std::string name;
  double period_s = 0.0;
  std::uint64_t ticks = 0;         ///< steps run
  std::uint64_t misses = 0;        ///< steps that ended after the next release, and releases skipped
  core::DurationSummary lateness;  ///< step start after its release
  core::DurationSummary compute;   ///< step duration
};

/// What a rate does when it falls a whole period behind.
enum class Overrun { kSkip, kCatchUp };

class WallClockExecutor {
 public:
  explicit WallClockExecutor(ThreadSettings settings = {});
  ~WallClockExecutor();
  WallClockExecutor(const WallClockExecutor&) = delete;
  WallClockExecutor& operator=(const WallClockExecutor&) = delete;

  /// The rate's overrun policy is kCatchUp if any of its components asks for it.
  void add(sim::Component& component, double period_s, std::string name, Overrun overrun = Overrun::kSkip);
  /// After every tick of the components of this period, on their thread; true ends the run.
  void observe(sim::Observer& observer, double period_s);

  /// Runs until an observer or stop() ends it, or for max_duration_s; returns the time reached.
  /// The steps' times count from epoch_monotonic_ns (CLOCK_MONOTONIC; 0: the start), the first
  /// release being the first whole period 20 ms or more from now.
  double run(double max_duration_s, std::int64_t epoch_monotonic_ns = 0);
  /// Ends the run from any thread (async-signal-safe: it only stores a flag).
  void stop() { stop_.store(true); }
  bool stopping() const { return stop_.load(); }

  std::vector<ComponentTiming> timings() const;
  /// What the system did not grant (real-time priority, CPU affinity), one line each.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  struct Entry;
  struct Group;
  void runGroup(Group& group, std::size_t index);
  /// The calling thread's priority and CPU as the settings ask; a note where not granted.
  void applyThreadSettings(std::size_t index);
  void note(std::string text);
  Group& groupOf(double period_s);

  ThreadSettings settings_;
  std::vector<std::unique_ptr<Group>> groups_;
  std::vector<std::string> notes_;
  std::mutex notes_mutex_;  // the threads note while they start
  std::atomic<bool> stop_{false};
  std::int64_t epoch_ns_ = 0, start_ns_ = 0, end_ns_ = 0;
};

/// CLOCK_MONOTONIC now [ns].
std::int64_t monotonicNow_ns();

/// One instant on both clocks: the executor's (monotonic) and the stamps' (the system clock, as
/// ROS time), so a process's local time and its messages' stamps have one epoch.
struct Epoch {
  std::int64_t monotonic_ns = 0, realtime_ns = 0;
  static Epoch now();
};

}  // namespace codrive::rt
