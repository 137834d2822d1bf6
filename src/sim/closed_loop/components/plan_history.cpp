#include "sim/closed_loop/components/plan_history.hpp"

#include <algorithm>
#include <cmath>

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
    if (stamp_s < s.t_s.front() || stamp_s > s.t_s.back()) return {};
    const std::size_t k = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(s.t_s.begin(), s.t_s.end(), stamp_s) - s.t_s.begin()),
        s.t_s.size() - 1);
    const double w = (stamp_s - s.t_s[k - 1]) / (s.t_s[k] - s.t_s[k - 1]);
    PlanOffset o;
    o.valid = true;
    o.n_m = n_m - ((1.0 - w) * s.n_m[k - 1] + w * s.n_m[k]);
    o.mu_rad = std::remainder(mu_rad - ((1.0 - w) * s.mu_rad[k - 1] + w * s.mu_rad[k]), 2.0 * M_PI);
    return o;
  }
  return {};
}

}  // namespace codrive::sim
