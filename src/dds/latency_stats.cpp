#include "dds/latency_stats.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::dds {

LatencyStats::LatencyStats() : bins_(kBins, 0) {}

void LatencyStats::record(double latency_s) {
  if (std::isnan(latency_s)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const double bin = std::floor(std::max(latency_s, 0.0) / kBin_s);
  if (bin < kBins) ++bins_[static_cast<std::size_t>(bin)];
  max_s_ = count_ == 0 ? latency_s : std::max(max_s_, latency_s);
  min_s_ = count_ == 0 ? latency_s : std::min(min_s_, latency_s);
  ++count_;
}

double LatencyStats::quantileLocked(double q) const {
  // the first bin by whose end at least a share q of the samples had arrived
  const auto rank = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen >= rank) return std::min(static_cast<double>(i + 1) * kBin_s, max_s_);
  }
  return max_s_;  // among the samples above the histogram
}

LatencySummary LatencyStats::summary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  LatencySummary s;
  s.count = count_;
  if (count_ == 0) return s;
  s.p50_s = quantileLocked(0.50);
  s.p99_s = quantileLocked(0.99);
  s.max_s = max_s_;
  s.min_s = min_s_;
  return s;
}

void LatencyStats::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fill(bins_.begin(), bins_.end(), 0u);
  count_ = 0;
  max_s_ = min_s_ = 0.0;
}

}  // namespace codrive::dds
