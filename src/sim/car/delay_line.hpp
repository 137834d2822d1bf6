#pragma once
// A pure time delay for sampled signals: a fixed-capacity ring of time-stamped samples, sized at
// construction so pushing and reading never allocate. output() is the newest sample that is at
// least `delay_s` older than the newest pushed sample (the initial value until one is).
#include <cmath>
#include <cstddef>
#include <vector>

namespace codrive::sim {

template <class T>
class DelayLine {
 public:
  /// min_period_s: the shortest expected spacing of pushes; it sizes the ring. Pushing faster
  /// than that drops the oldest samples, i.e. the delay then shrinks rather than the memory grows.
  DelayLine(double delay_s, double min_period_s, const T& initial)
      : delay_s_(delay_s),
        ring_(static_cast<std::size_t>(std::ceil(delay_s / min_period_s)) + 3) {
    reset(initial);
  }

  void reset(const T& initial) {
    head_ = 0;
    size_ = 1;
    ring_[0] = Sample{-1e300, initial};
  }

  void push(double t_s, const T& value) {
    if (size_ == ring_.size()) {  // full: drop the oldest
      head_ = next(head_);
      --size_;
    }
    ring_[(head_ + size_) % ring_.size()] = Sample{t_s, value};
    ++size_;
    // Advance the output while the following sample is old enough (1e-9 s absorbs the rounding
    // of accumulated time stamps).
    const double release_s = t_s - delay_s_ + 1e-9;
    while (size_ > 1 && ring_[next(head_)].t_s <= release_s) {
      head_ = next(head_);
      --size_;
    }
  }

  const T& output() const { return ring_[head_].value; }
  double outputTime_s() const { return ring_[head_].t_s; }
  double delay_s() const { return delay_s_; }

 private:
  struct Sample {
    double t_s = 0.0;
    T value{};
  };
  std::size_t next(std::size_t i) const { return (i + 1) % ring_.size(); }

  double delay_s_;
  std::vector<Sample> ring_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace codrive::sim
