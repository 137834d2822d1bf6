#pragma once
// The latencies of one link (a DDS subscription): how many samples, their median, 99th
// percentile and extremes. Thread-safe: a listener thread records while another reads. Memory is
// fixed at construction: a histogram of 10 us bins up to 1 s (400 kB), the exact extremes beside.
#include <mutex>

#include "core/duration_histogram.hpp"

namespace codrive::dds {

using LatencySummary = core::DurationSummary;

class LatencyStats {
 public:
  static constexpr double kBin_s = 10e-6;
  static constexpr int kBins = 100000;  ///< [0, 1 s); a longer latency counts in count and max only

  LatencyStats() : histogram_(kBin_s, kBins) {}
  /// One sample's latency (a negative one counts in the first bin; NaN not at all).
  void record(double latency_s) {
    std::lock_guard<std::mutex> lock(mutex_);
    histogram_.record(latency_s);
  }
  LatencySummary summary() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return histogram_.summary();
  }
  void reset() {
    std::lock_guard<std::mutex> lock(mutex_);
    histogram_.reset();
  }

 private:
  mutable std::mutex mutex_;
  core::DurationHistogram histogram_;
};

}  // namespace codrive::dds
