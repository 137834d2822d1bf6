#pragma once
// A fault injector sits on a link between a producer and its readers: each new message is
// passed on after a fault function has had the chance to change it (a plan that leaves the
// track, a failed solve, a NaN estimate), or dropped when a loss function says so for its time
// (a producer that stops sending). Stepped right after the producer at its rate, with a
// zero-latency link in between, it adds no delay. For tests of the safety layer.
#include <cstdint>
#include <functional>

#include "loop/executor.hpp"
#include "loop/link_ends.hpp"

namespace codrive::sim {

template <class T>
class FaultInjector final : public Component {
 public:
  using Fault = std::function<void(double t_s, T& message)>;
  using Loss = std::function<bool(double t_s)>;
  FaultInjector(Receiver<T>& in, Sender<T>& out, Fault fault, Loss lost = {})
      : in_(in), out_(out), fault_(std::move(fault)), lost_(std::move(lost)) {}

  void step(double t_s) override {
    const T* m = in_.receive(t_s);
    if (!m || in_.deliveredCount() == seen_) return;
    seen_ = in_.deliveredCount();
    if (lost_ && lost_(t_s)) return;
    message_ = *m;
    if (fault_) fault_(t_s, message_);
    out_.send(t_s, message_);
  }

 private:
  Receiver<T>& in_;
  Sender<T>& out_;
  Fault fault_;
  Loss lost_;
  T message_{};
  std::uint64_t seen_ = 0;
};

}  // namespace codrive::sim
