#include "loop/components/plan_history.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/time_bracket.hpp"

namespace codrive::sim {

void PlanHistory::add(const PlanMessage& plan) {
  const std::size_t n = std::min({plan.targets.t_s.size(), plan.plan_n_m.size(), plan.plan_mu_rad.size()});
  if (n < 2) return;  // nothing to judge a car against
  Slot& s = slots_[next_];
  s.made_s = plan.t_s;
  s.t_s.assign(plan.targets.t_s.begin(), plan.targets.t_s.begin() + static_cast<std::ptrdiff_t>(n));
  s.n_m.assign(plan.plan_n_m.begin(), plan.plan_n_m.begin() + static_cast<std::ptrdiff_t>(n));
  s.mu_rad.assign(plan.plan_mu_rad.begin(), plan.plan_mu_rad.begin() + static_cast<std::ptrdiff_t>(n));
  next_ = (next_ + 1) % slots_.size();
  count_ = std::min(count_ + 1, slots_.size());
}

PlanOffset PlanHistory::offset(double made_from_s, double made_by_s, double stamp_s, double n_m, double mu_rad) const {
  PlanOffset nearest;
  for (std::size_t i = 1; i <= count_; ++i) {  // newest first
    const Slot& s = slots_[(next_ + slots_.size() - i) % slots_.size()];
    if (s.made_s > made_by_s + 1e-9) continue;
    if (s.made_s < made_from_s - 1e-9) break;
    const core::TimeBracket b = core::bracket(s.t_s, stamp_s);
    if (!b.valid) continue;
    const double dn_m = n_m - b.at(s.n_m);
    const double dmu_rad = core::wrapAngle(mu_rad - b.at(s.mu_rad));
    if (!nearest.valid || std::abs(dn_m) < std::abs(nearest.n_m)) nearest.n_m = dn_m;
    if (!nearest.valid || std::abs(dmu_rad) < std::abs(nearest.mu_rad)) nearest.mu_rad = dmu_rad;
    nearest.valid = true;
  }
  return nearest;
}

}  // namespace codrive::sim
