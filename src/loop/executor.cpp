#include "loop/executor.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {

void Executor::add(Component& component, double period_s) {
  const auto every = std::max<std::int64_t>(1, std::llround(period_s / dt_s_));
  components_.push_back({&component, every});
}

double Executor::run(double t_end_s) {
  for (;; ++ticks_) {
    // time from the tick count: no accumulated rounding
    const double t = ticks_ * dt_s_;
    for (const Entry& e : components_)
      if (ticks_ % e.every == 0) e.component->step(t);
    const double t_next = (ticks_ + 1) * dt_s_;
    bool stop = false;
    for (Observer* o : observers_) stop = o->observe(t_next) || stop;
    if (stop || t_next > t_end_s) {
      ++ticks_;
      return t_next;
    }
  }
}

}  // namespace codrive::sim
