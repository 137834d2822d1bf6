#include "core/duration_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::core {

DurationHistogram::DurationHistogram(double bin_s, std::size_t bins) : bin_s_(bin_s), bins_(bins, 0) {}

void DurationHistogram::record(double duration_s) {
  if (std::isnan(duration_s)) return;
  const double bin = std::floor(std::max(duration_s, 0.0) / bin_s_);
  if (bin < static_cast<double>(bins_.size())) ++bins_[static_cast<std::size_t>(bin)];
  max_s_ = count_ == 0 ? duration_s : std::max(max_s_, duration_s);
  min_s_ = count_ == 0 ? duration_s : std::min(min_s_, duration_s);
  ++count_;
}

double DurationHistogram::quantile(double q) const {
  // the first bin by whose end at least a share q of the samples had come
  const auto rank = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen >= rank) return std::min(static_cast<double>(i + 1) * bin_s_, max_s_);
  }
  return max_s_;  // among the samples beyond the histogram
}

DurationSummary DurationHistogram::summary() const {
  DurationSummary s;
  s.count = count_;
  if (count_ == 0) return s;
  s.p50_s = quantile(0.50);
  s.p99_s = quantile(0.99);
  s.max_s = max_s_;
  s.min_s = min_s_;
  return s;
}

void DurationHistogram::reset() {
  std::fill(bins_.begin(), bins_.end(), 0u);
  count_ = 0;
  max_s_ = min_s_ = 0.0;
}

}  // namespace codrive::core
