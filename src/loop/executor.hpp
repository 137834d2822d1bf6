#pragma once
// A small multi-rate executor: a base tick (the plant's 1 kHz), components stepped when their
// period is due, observers after every base tick. It knows nothing of what the components do
// or exchange; they talk over links (link.hpp) only.
//
// One base tick at t = k * dt: every due component, in the order added, gets step(t); then
// every observer gets observe(t + dt) (the plant has advanced to t + dt). The run ends when an
// observer asks to stop, or at t_end_s.
#include <cstdint>
#include <vector>

namespace codrive::sim {

class Component {
 public:
  virtual ~Component() = default;
  /// One tick at time t_s (its period after the last one).
  virtual void step(double t_s) = 0;
};

class Observer {
 public:
  virtual ~Observer() = default;
  /// After every base tick, with the time the plant has reached. Returns true to end the run.
  virtual bool observe(double t_s) = 0;
};

class Executor {
 public:
  explicit Executor(double base_period_s) : dt_s_(base_period_s) {}

  /// period_s must be a whole multiple of the base period (rounded to the nearest one).
  void add(Component& component, double period_s);
  void observe(Observer& observer) { observers_.push_back(&observer); }

  /// Runs from t = 0 until an observer stops it or t_end_s; returns the time reached.
  double run(double t_end_s);
  std::int64_t ticks() const { return ticks_; }
  double basePeriod_s() const { return dt_s_; }

 private:
  struct Entry {
    Component* component;
    std::int64_t every;
  };
  double dt_s_;
  std::vector<Entry> components_;
  std::vector<Observer*> observers_;
  std::int64_t ticks_ = 0;
};

}  // namespace codrive::sim
