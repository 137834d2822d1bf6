#pragma once
// A link between two components with that link's latency: a message sent at time t arrives at
// t + latency; a reader gets the newest message that has arrived by its own time. The latency
// is fixed, or a function of the message (e.g. the MPC's measured computation time). Arrivals
// keep the send order: a message never overtakes an earlier one on the same link (a single
// producer publishes in order). Fixed capacity, sized at construction: sending and receiving do
// not allocate (beyond what copying a message into a slot of the same size needs); a link that
// fills up drops its oldest message in flight.
//
// Several readers may read one link if each reads at non-decreasing times (what the executor
// guarantees); receive() never consumes a message another reader still needs, because every
// reader wants the newest arrived one. Observers read lastSent(): the newest message put on the
// link, as a recorder listening at the sender would.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "loop/link_ends.hpp"

namespace codrive::sim {

template <class T>
class Link final : public Sender<T>, public Receiver<T> {
 public:
  using LatencyOf = std::function<double(const T&)>;

  /// capacity: messages in flight at once (at least latency / sender period + 1).
  Link(double latency_s, std::size_t capacity) : fixed_latency_s_(latency_s), ring_(capacity + 1) {}
  Link(LatencyOf latency_of, std::size_t capacity) : latency_of_(std::move(latency_of)), ring_(capacity + 1) {}

  /// A message that counts as arrived before anything sent (the state before the start).
  void prime(const T& value) override {
    delivered_ = value;
    has_delivered_ = true;
  }

  void send(double t_s, const T& value) override {
    const double latency = latency_of_ ? latency_of_(value) : fixed_latency_s_;
    double arrives = t_s + (latency > 0.0 ? latency : 0.0);
    if (pending_ > 0 && arrives < last_arrival_s_) arrives = last_arrival_s_;  // keep the order
    if (pending_ + 1 == ring_.size()) {  // full: the oldest in flight arrives early
      deliverFirst();
    }
    Slot& slot = ring_[(first_ + pending_) % ring_.size()];
    slot.sent_s = t_s;
    slot.arrives_s = arrives;
    slot.value = value;
    ++pending_;
    last_arrival_s_ = arrives;
    last_sent_s_ = t_s;
    ++sent_;
    last_sent_index_ = (first_ + pending_ - 1) % ring_.size();
  }

  /// The newest message arrived by t_s (nullptr when none has, nor was primed).
  const T* receive(double t_s) override {
    // 1e-9 s absorbs the rounding of accumulated time stamps
    while (pending_ > 0 && ring_[first_].arrives_s <= t_s + 1e-9) deliverFirst();
    return has_delivered_ ? &delivered_ : nullptr;
  }

  /// The newest message sent (for observers); nullptr before the first send.
  const T* lastSent() const {
    if (sent_ == 0) return nullptr;
    return pending_ > 0 ? &ring_[last_sent_index_].value : &delivered_;
  }
  double lastSentTime_s() const { return last_sent_s_; }
  /// Messages sent so far (observers tell a new message by it).
  std::uint64_t sentCount() const { return sent_; }
  /// Messages delivered to a reader so far, and the send time of the last one.
  std::uint64_t deliveredCount() const override { return delivered_count_; }
  double deliveredSentTime_s() const { return delivered_sent_s_; }
  /// The fixed latency (0 when the latency is a function of the message).
  double latency_s() const { return latency_of_ ? 0.0 : fixed_latency_s_; }

 private:
  struct Slot {
    double sent_s = 0.0;
    double arrives_s = 0.0;
    T value{};
  };
  std::size_t next(std::size_t i) const { return (i + 1) % ring_.size(); }
  void deliverFirst() {
    std::swap(delivered_, ring_[first_].value);  // keeps both buffers' storage
    delivered_sent_s_ = ring_[first_].sent_s;
    has_delivered_ = true;
    ++delivered_count_;
    first_ = next(first_);
    --pending_;
  }

  double fixed_latency_s_ = 0.0;
  LatencyOf latency_of_;
  std::vector<Slot> ring_;
  std::size_t first_ = 0, pending_ = 0, last_sent_index_ = 0;
  double last_arrival_s_ = 0.0, last_sent_s_ = 0.0, delivered_sent_s_ = -1e300;
  std::uint64_t sent_ = 0, delivered_count_ = 0;
  T delivered_{};
  bool has_delivered_ = false;
};

}  // namespace codrive::sim
