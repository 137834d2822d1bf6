#include "solver/ocp_ipm/filter.hpp"

#include <algorithm>

namespace codrive::solver {

bool Filter::acceptable(double theta, double phi) const {
  for (const Entry& e : entries_)
    if (theta >= e.theta && phi >= e.phi) return false;
  return true;
}

void Filter::add(double theta, double phi) {
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) { return e.theta >= theta && e.phi >= phi; }),
                 entries_.end());
  if (entries_.size() == entries_.capacity()) {
    // Full (it never is in practice): forget the entry with the largest theta.
    entries_.erase(std::max_element(entries_.begin(), entries_.end(),
                                    [](const Entry& a, const Entry& b) { return a.theta < b.theta; }));
  }
  entries_.push_back({theta, phi});
}

}  // namespace codrive::solver
