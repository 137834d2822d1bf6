#pragma once
// A link between components on different threads (or fed by a transport's receive thread): one
// sender, any number of readers added before the run, each with its own Link (link.hpp) behind a
// mutex with priority inheritance (pi_mutex.hpp), so every reader sees the link's latency on its
// own clock and a copy of the message that no other thread touches. Sending locks each reader's
// end in turn; receiving locks only the reader's own. Copying a message into a reader's copy of
// the same size does not allocate.
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "loop/link.hpp"
#include "loop/link_ends.hpp"
#include "realtime/pi_mutex.hpp"

namespace codrive::rt {

template <class T>
class SharedLink final : public sim::Sender<T> {
 public:
  using LatencyOf = typename sim::Link<T>::LatencyOf;
  SharedLink(double latency_s, std::size_t capacity)
      : make_([latency_s, capacity] { return sim::Link<T>(latency_s, capacity); }) {}
  SharedLink(LatencyOf latency_of, std::size_t capacity)
      : make_([latency_of, capacity] { return sim::Link<T>(latency_of, capacity); }) {}

  /// A new reader's end (before the run: adding is not thread-safe). It lives as long as the link.
  sim::Receiver<T>& addReader() {
    ends_.push_back(std::make_unique<End>(make_()));
    if (primed_) ends_.back()->link.prime(*primed_);
    return *ends_.back();
  }

  void send(double t_s, const T& value) override {
    for (auto& end : ends_) {
      std::lock_guard<PiMutex> lock(end->mutex);
      end->link.send(t_s, value);
    }
  }
  void prime(const T& value) override {
    primed_ = std::make_unique<T>(value);
    for (auto& end : ends_) {
      std::lock_guard<PiMutex> lock(end->mutex);
      end->link.prime(value);
    }
  }

 private:
  struct End final : sim::Receiver<T> {
    explicit End(sim::Link<T> l) : link(std::move(l)) {}
    const T* receive(double t_s) override {
      std::lock_guard<PiMutex> lock(mutex);
      const T* newest = link.receive(t_s);
      delivered = link.deliveredCount();
      if (!newest) return nullptr;
      copy = *newest;
      return &copy;
    }
    std::uint64_t deliveredCount() const override { return delivered; }

    PiMutex mutex;
    sim::Link<T> link;
    T copy{};
    std::uint64_t delivered = 0;  // as of this reader's last receive (read on its own thread)
  };
  std::function<sim::Link<T>()> make_;
  std::vector<std::unique_ptr<End>> ends_;
  std::unique_ptr<T> primed_;
};

}  // namespace codrive::rt
