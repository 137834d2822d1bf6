#include "realtime/timing_stats.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::rt {
namespace {

constexpr double kBin_s = 1e-6;
constexpr std::size_t kBins = 100000;  // 100 ms

}  // namespace

TimingStats::TimingStats() : bins_(kBins, 0) {}

void TimingStats::record(double duration_s) {
  const double d = std::isfinite(duration_s) ? std::max(duration_s, 0.0) : 1e9;
  const auto bin = static_cast<std::size_t>(std::min(d / kBin_s, static_cast<double>(kBins - 1)));
  ++bins_[bin];
  ++count_;
  max_s_ = std::max(max_s_, d);
}

double TimingStats::quantile(double q) const {
  // the upper edge of the bin that holds the q-quantile (never below the truth)
  const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::uint64_t>(rank, 1)) return std::min((static_cast<double>(i) + 1.0) * kBin_s, max_s_);
  }
  return max_s_;
}

TimingSummary TimingStats::summary() const {
  TimingSummary s;
  s.count = count_;
  if (count_ == 0) return s;
  s.p50_s = quantile(0.5);
  s.p99_s = quantile(0.99);
  s.max_s = max_s_;
  return s;
}

}  // namespace codrive::rt
