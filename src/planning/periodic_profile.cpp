#include "planning/periodic_profile.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::planning {

PeriodicProfile::PeriodicProfile(std::vector<double> s_m, std::vector<double> values, double length_m)
    : s_(std::move(s_m)), v_(std::move(values)), length_(length_m) {}

double PeriodicProfile::at(double s) const {
  if (s_.empty()) return 1e9;
  s = std::fmod(s, length_);
  if (s < 0.0) s += length_;
  const std::size_t i1 = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  std::size_t i0 = i1 - 1, j = i1;
  double s0, s1, q = s;
  if (i1 == 0 || i1 == s_.size()) {  // between the last sample and the first one of the next lap
    i0 = s_.size() - 1;
    j = 0;
    s0 = s_[i0];
    s1 = s_[0] + length_;
    if (i1 == 0) q += length_;
  } else {
    s0 = s_[i0];
    s1 = s_[j];
  }
  const double w = s1 > s0 ? (q - s0) / (s1 - s0) : 0.0;
  return v_[i0] + std::clamp(w, 0.0, 1.0) * (v_[j] - v_[i0]);
}

}  // namespace codrive::planning
