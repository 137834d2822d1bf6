#include "loop/components/plan_history.hpp"

#include <algorithm>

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

PlanOffset PlanHistory::offset(double made_by_s, double stamp_s, double n_m, double mu_rad) const {
  // newest first: the first one made by then
  for (std::size_t i = 1; i <= count_; ++i) {
    const Slot& s = slots_[(next_ + slots_.size() - i) % slots_.size()];
    if (s.made_s > made_by_s + 1e-9) continue;
    const core::TimeBracket b = core::bracket(s.t_s, stamp_s);
    if (!b.valid) return {};
    PlanOffset o;
    o.valid = true;
    o.n_m = n_m - b.at(s.n_m);
    o.mu_rad = core::wrapAngle(mu_rad - b.at(s.mu_rad));
    return o;
  }
  return {};
}

}  // namespace codrive::sim
