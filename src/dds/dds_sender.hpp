#pragma once
// A Sender (loop/link_ends.hpp) that publishes on a DDS topic: each message is converted to its
// ROS 2 type (DdsType<T>) and written, its source timestamp the send time t_s, so a reader knows
// when it was sent as well as the time its stamp names. One thread sends on a sender.
#include <cstdint>
#include <string>
#include <string_view>

#include <dds/dds.h>

#include "dds/dds_type.hpp"
#include "dds/endpoints.hpp"
#include "dds/participant.hpp"
#include "dds/stamp_clock.hpp"
#include "loop/link_ends.hpp"

namespace codrive::dds {

template <class T>
class DdsSender final : public sim::Sender<T> {
  using Binding = DdsType<T>;

 public:
  /// Writes on participant.topicName(name) with the QoS profile; the participant and the clock
  /// outlive the sender. Throws std::runtime_error when Cyclone cannot make the topic or writer.
  DdsSender(const Participant& participant, const StampClock& clock, std::string_view name = Binding::kTopic,
            Qos qos = Binding::kQos)
      : clock_(clock),
        topic_name_(participant.topicName(name)),
        topic_(createTopic(participant, Binding::descriptor(), name)),
        writer_(createWriter(participant, topic_, qos)) {}

  /// Writes the message; sent at t_s on the clock.
  void send(double t_s, const T& value) override { write(value, clock_.absolute_ns(t_s)); }
  /// Writes the message now: on a latched topic, what a reader that comes later gets first.
  void prime(const T& value) override { write(value, StampClock::systemNow_ns()); }

  /// Messages written, and those Cyclone refused (a reliable writer blocked too long).
  std::uint64_t writtenCount() const { return written_; }
  std::uint64_t failedCount() const { return failed_; }
  const std::string& topicName() const { return topic_name_; }
  /// Waits until every matched reader has acknowledged what was written (a reliable writer),
  /// at most timeout_s; false when some had not.
  bool waitForAcks(double timeout_s) const {
    return dds_wait_for_acks(writer_.get(), static_cast<dds_duration_t>(timeout_s * 1e9)) == DDS_RETCODE_OK;
  }
  /// Readers this sender's writer has matched (0 before discovery has found one).
  int matchedReaders() const {
    dds_publication_matched_status_t status{};
    return dds_get_publication_matched_status(writer_.get(), &status) < 0 ? 0 : static_cast<int>(status.current_count);
  }

 private:
  void write(const T& value, std::int64_t sent_ns) {
    typename Binding::type sample{};
    Binding::toDds(value, clock_, scratch_, sample);
    if (dds_write_ts(writer_.get(), &sample, static_cast<dds_time_t>(sent_ns)) < 0)
      ++failed_;
    else
      ++written_;
  }

  const StampClock& clock_;
  std::string topic_name_;
  typename Binding::Scratch scratch_;
  std::uint64_t written_ = 0;
  std::uint64_t failed_ = 0;
  Entity topic_;
  Entity writer_;  // last: deleted first
};

}  // namespace codrive::dds
