#pragma once
// The step a controller integrates over, from the tick times it is called with.
#include <algorithm>
#include <cmath>

namespace codrive::control {

class ControlClock {
 public:
  /// Time since the last tick, bounded so a stall does not dump a large step into integrators;
  /// 0 on the first tick or when time does not advance. A non-finite t_s is skipped.
  double tick(double t_s) {
    constexpr double kMaxStep_s = 0.05;  // ten 200 Hz ticks
    if (!std::isfinite(t_s)) return 0.0;
    const double dt = has_previous_ ? t_s - previous_t_s_ : 0.0;
    previous_t_s_ = t_s;
    has_previous_ = true;
    return dt > 0.0 ? std::min(dt, kMaxStep_s) : 0.0;
  }
  void reset() { has_previous_ = false; }

 private:
  double previous_t_s_ = 0.0;
  bool has_previous_ = false;
};

/// The estimate's value, or the fallback when the estimator has none.
inline double finiteOr(double value, double fallback) { return std::isfinite(value) ? value : fallback; }

}  // namespace codrive::control
