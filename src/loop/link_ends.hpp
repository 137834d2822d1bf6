#pragma once
// The two ends of a link as a component sees them: it sends on a Sender and receives from a
// Receiver, and never knows what carries the messages between them. In one process and simulated
// time that is a Link (link.hpp); across threads a SharedLink (realtime/shared_link.hpp); across
// processes a DDS topic (dds/). Time stamps t_s are the local executor's clock, in seconds.
#include <cstdint>

namespace codrive::sim {

template <class T>
class Sender {
 public:
  virtual ~Sender() = default;
  /// Puts a message produced at t_s on its way.
  virtual void send(double t_s, const T& value) = 0;
  /// A message that counts as arrived before anything sent (the state before the start).
  virtual void prime(const T& value) = 0;
};

template <class T>
class Receiver {
 public:
  virtual ~Receiver() = default;
  /// The newest message arrived by t_s (nullptr when none has, nor was primed). The pointer
  /// stays valid until this reader's next receive.
  virtual const T* receive(double t_s) = 0;
  /// Messages delivered to this reader so far (a reader tells a new message by it).
  virtual std::uint64_t deliveredCount() const = 0;
};

}  // namespace codrive::sim
