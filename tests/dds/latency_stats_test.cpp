// Latency statistics: count, quantiles to the 10 us bin, exact extremes, from several threads.
#include <gtest/gtest.h>

#include <limits>
#include <thread>
#include <vector>

#include "dds/latency_stats.hpp"

namespace codrive::dds {
namespace {

TEST(LatencyStats, EmptyIsAllZero) {
  const LatencySummary s = LatencyStats().summary();
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.p50_s, 0.0);
  EXPECT_EQ(s.max_s, 0.0);
}

TEST(LatencyStats, QuantilesToTheBinExtremesExact) {
  LatencyStats stats;
  for (int i = 1; i <= 100; ++i) stats.record(i * 1e-4);  // 0.1 ms .. 10 ms
  const LatencySummary s = stats.summary();
  EXPECT_EQ(s.count, 100u);
  EXPECT_NEAR(s.p50_s, 5e-3, LatencyStats::kBin_s);
  EXPECT_NEAR(s.p99_s, 9.9e-3, LatencyStats::kBin_s);
  EXPECT_GE(s.p50_s, 5e-3 - 1e-12);  // the bin's upper edge: never below the sample
  EXPECT_DOUBLE_EQ(s.max_s, 1e-2);
  EXPECT_DOUBLE_EQ(s.min_s, 1e-4);
}

TEST(LatencyStats, OneValueIsItsOwnQuantile) {
  LatencyStats stats;
  stats.record(35e-6);
  const LatencySummary s = stats.summary();
  EXPECT_DOUBLE_EQ(s.p50_s, 35e-6);  // the bin's edge capped at the maximum
  EXPECT_DOUBLE_EQ(s.p99_s, 35e-6);
}

TEST(LatencyStats, BeyondTheHistogramAndBelowZero) {
  LatencyStats stats;
  stats.record(-2e-6);  // a sender's clock ahead
  stats.record(2.5);    // beyond 1 s
  stats.record(std::numeric_limits<double>::quiet_NaN());  // not counted
  const LatencySummary s = stats.summary();
  EXPECT_EQ(s.count, 2u);
  EXPECT_DOUBLE_EQ(s.min_s, -2e-6);
  EXPECT_DOUBLE_EQ(s.max_s, 2.5);
  EXPECT_DOUBLE_EQ(s.p99_s, 2.5);
  stats.reset();
  EXPECT_EQ(stats.summary().count, 0u);
}

TEST(LatencyStats, RecordsFromSeveralThreads) {
  LatencyStats stats;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&stats] {
      for (int i = 0; i < 10000; ++i) stats.record(1e-5 * (i % 100));
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(stats.summary().count, 40000u);
}

}  // namespace
}  // namespace codrive::dds
