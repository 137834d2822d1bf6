#pragma once
// Where a time lies on a trajectory's increasing sample times, for linear interpolation between
// the two samples around it (a plan's value at an estimate's stamp).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace codrive::core {

struct TimeBracket {
  bool valid = false;  ///< t lies within the samples (and there are at least two)
  std::size_t i = 0;   ///< t between samples i - 1 and i ...
  double w = 0.0;      ///< ... this share of the way
  /// The samples v (one per time) interpolated at t (valid brackets only).
  double at(const std::vector<double>& v) const { return (1.0 - w) * v[i - 1] + w * v[i]; }
};

inline TimeBracket bracket(const std::vector<double>& t_s, double t) {
  const std::size_t n = t_s.size();
  if (n < 2 || t < t_s.front() || t > t_s.back()) return {};
  TimeBracket b;
  b.valid = true;
  b.i = std::min<std::size_t>(static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), t) - t_s.begin()),
                              n - 1);
  b.w = (t - t_s[b.i - 1]) / (t_s[b.i] - t_s[b.i - 1]);
  return b;
}

}  // namespace codrive::core
