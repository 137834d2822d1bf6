// The wall-clock executor: components released on their own periods on real threads, in the
// order added within a rate, with deadlines counted. Bounds are loose: a loaded CI machine may
// delay a release by milliseconds, never by whole tenths of the run.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "realtime/wall_clock_executor.hpp"

namespace codrive::rt {
namespace {

struct Counter final : sim::Component {
  void step(double t_s) override { times.push_back(t_s); }
  std::vector<double> times;
};

struct Sleeper final : sim::Component {
  explicit Sleeper(double sleep_s) : sleep_s(sleep_s) {}
  void step(double) override { std::this_thread::sleep_for(std::chrono::duration<double>(sleep_s)); }
  double sleep_s;
};

struct StopAt final : sim::Observer {
  explicit StopAt(double t_end_s) : t_end_s(t_end_s) {}
  bool observe(double t_s) override { return t_s >= t_end_s; }
  double t_end_s;
};

TEST(WallClockExecutor, StepsEachRateOnItsOwnPeriodWithReleaseTimes) {
  Counter fast, slow;
  WallClockExecutor executor;
  executor.add(fast, 1e-3, "fast");
  executor.add(slow, 5e-3, "slow");
  const double reached = executor.run(0.2);
  EXPECT_GT(reached, 0.19);
  ASSERT_GE(slow.times.size(), 30u);
  ASSERT_GE(fast.times.size(), 150u);
  // the time a step gets is its release, k periods after the epoch, whatever the thread's delay
  for (std::size_t k = 0; k < slow.times.size(); ++k) EXPECT_NEAR(slow.times[k], 5e-3 * static_cast<double>(k), 1e-9);
  EXPECT_NEAR(fast.times.back(), 0.2, 2e-3);
  const auto timings = executor.timings();
  ASSERT_EQ(timings.size(), 2u);
  EXPECT_EQ(timings[0].name, "fast");
  EXPECT_EQ(timings[0].ticks, fast.times.size());
  EXPECT_LT(timings[1].lateness.p50_s, 2e-3);
}

TEST(WallClockExecutor, CountsAStepThatOverrunsItsPeriodAsAMissAndSkipsAhead) {
  Sleeper slow_step(3e-3);  // 3 ms of work every 1 ms
  WallClockExecutor executor;
  executor.add(slow_step, 1e-3, "overrun");
  executor.run(0.1);
  const ComponentTiming timing = executor.timings().at(0);
  EXPECT_LT(timing.ticks, 50u);            // not run back to back to catch up
  EXPECT_GT(timing.misses, timing.ticks);  // every tick late, and the skipped releases
  EXPECT_GE(timing.compute.p50_s, 3e-3);
}

/// 20 ms of work once, at its tenth step, then none.
struct Stall final : sim::Component {
  void step(double t_s) override {
    if (++steps == 10) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    times.push_back(t_s);
  }
  int steps = 0;
  std::vector<double> times;
};

TEST(WallClockExecutor, APlantCatchesUpAfterAStallAControllerSkipsAhead) {
  Stall plant, controller;
  WallClockExecutor executor;
  executor.add(plant, 1e-3, "plant", Overrun::kCatchUp);
  executor.add(controller, 2e-3, "controller");
  executor.run(0.1);
  // the plant steps every release, each period of wall time once: its physics keep up
  ASSERT_GE(plant.times.size(), 95u);
  for (std::size_t k = 1; k < plant.times.size(); ++k) EXPECT_NEAR(plant.times[k] - plant.times[k - 1], 1e-3, 1e-9);
  // the controller skips the releases the stall took (each a miss)
  bool skipped = false;
  for (std::size_t k = 1; k < controller.times.size(); ++k) skipped |= controller.times[k] - controller.times[k - 1] > 3e-3;
  EXPECT_TRUE(skipped);
  EXPECT_GE(executor.timings().at(1).misses, 8u);
}

TEST(WallClockExecutor, AnObserverEndsEveryRate) {
  Counter fast, slow;
  StopAt stop(0.05);
  WallClockExecutor executor;
  executor.add(fast, 1e-3, "fast");
  executor.add(slow, 25e-3, "slow");
  executor.observe(stop, 1e-3);
  const double reached = executor.run(10.0);
  EXPECT_LT(reached, 1.0);
  EXPECT_NEAR(fast.times.back(), 0.05, 1.5e-3);
}

TEST(WallClockExecutor, SaysWhenRealTimePriorityIsNotGranted) {
  Counter c;
  ThreadSettings settings;
  settings.fifo_priority = 80;
  WallClockExecutor executor(settings);
  executor.add(c, 1e-3, "c");
  executor.run(0.01);
  // granted (root with CAP_SYS_NICE) or a note that says why not: never silent
  for (const std::string& note : executor.notes()) EXPECT_NE(note.find("SCHED_FIFO"), std::string::npos);
  EXPECT_GT(c.times.size(), 5u);
}

}  // namespace
}  // namespace codrive::rt
