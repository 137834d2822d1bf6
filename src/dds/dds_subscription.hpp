#pragma once
// A DDS topic's messages handed to a callback as codrive values: a reader whose listener takes
// every sample that has arrived, converts it (DdsType<T>) and calls the callback with the time it
// was sent (its source timestamp, as local time) and the value. The callback runs on Cyclone's
// thread that delivers the data (a receive thread, or a writer's in the same process), one call
// at a time; it must not write to a topic this subscription reads in the same process (the
// delivery would wait for the call that made it).
//
// The callback must not throw (it is called from C: a throw ends the program).
//
// Each sample's latency, its arrival (the clock at take) minus its send time, goes into a
// LatencyStats. A sample that is no T (DdsType<T>::fromDds refuses it) is counted and dropped.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include <dds/dds.h>

#include "dds/dds_type.hpp"
#include "dds/endpoints.hpp"
#include "dds/latency_stats.hpp"
#include "dds/participant.hpp"
#include "dds/sample_batch.hpp"
#include "dds/stamp_clock.hpp"

namespace codrive::dds {

struct ListenerDeleter {
  void operator()(dds_listener_t* listener) const { dds_delete_listener(listener); }
};

template <class T>
class DdsSubscription {
  using Binding = DdsType<T>;
  using Dds = typename Binding::type;

 public:
  using Callback = std::function<void(double sent_local_s, const T& value)>;

  /// Reads participant.topicName(name) with the QoS profile; the participant and the clock
  /// outlive the subscription. Calls may begin before the constructor returns (a latched
  /// sample). Throws std::runtime_error when Cyclone cannot make the topic or reader.
  DdsSubscription(const Participant& participant, const StampClock& clock, Callback callback,
                  std::string_view name = Binding::kTopic, Qos qos = Binding::kQos)
      : clock_(clock),
        callback_(std::move(callback)),
        topic_name_(participant.topicName(name)),
        samples_(Binding::descriptor()),
        topic_(createTopic(participant, Binding::descriptor(), name)),
        reader_(createReaderWithListener(participant, qos)) {}
  /// Deletes the reader first: Cyclone waits for a call in progress, and none begins after.
  ~DdsSubscription() { reader_.reset(); }
  DdsSubscription(const DdsSubscription&) = delete;
  DdsSubscription& operator=(const DdsSubscription&) = delete;

  LatencySummary latency() const { return latency_.summary(); }
  /// Samples handed to the callback, and samples dropped as no T.
  std::uint64_t receivedCount() const { return received_.load(); }
  std::uint64_t rejectedCount() const { return rejected_.load(); }
  const std::string& topicName() const { return topic_name_; }
  /// Writers this subscription's reader has matched (0 before discovery has found one).
  int matchedWriters() const {
    dds_subscription_matched_status_t status{};
    return dds_get_subscription_matched_status(reader_.get(), &status) < 0 ? 0 : static_cast<int>(status.current_count);
  }

 private:
  Entity createReaderWithListener(const Participant& participant, Qos qos) {
    const std::unique_ptr<dds_listener_t, ListenerDeleter> listener(dds_create_listener(this));
    dds_lset_data_available(listener.get(), &DdsSubscription::onDataAvailable);
    return createReader(participant, topic_, qos, listener.get());
  }

  static void onDataAvailable(dds_entity_t reader, void* self) noexcept {
    static_cast<DdsSubscription*>(self)->takeAll(reader);
  }

  void takeAll(dds_entity_t reader) {
    dds_return_t n;
    while ((n = dds_take(reader, samples_.pointers(), samples_.infos(), samples_.size(),
                         static_cast<std::uint32_t>(samples_.size()))) > 0) {
      const double arrival_s = clock_.now_s();
      for (dds_return_t i = 0; i < n; ++i) {
        const dds_sample_info_t& info = samples_.info(static_cast<std::size_t>(i));
        if (!info.valid_data) continue;  // an instance's state change, no data
        if (!Binding::fromDds(samples_.sample(static_cast<std::size_t>(i)), clock_, value_)) {
          ++rejected_;
          continue;
        }
        const double sent_s = clock_.localOf_s(info.source_timestamp);
        latency_.record(arrival_s - sent_s);
        ++received_;
        callback_(sent_s, value_);
      }
    }
  }

  static constexpr std::size_t kBatch = 8;

  const StampClock& clock_;
  Callback callback_;
  std::string topic_name_;
  LatencyStats latency_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> rejected_{0};
  SampleBatch<Dds, kBatch> samples_;  // used by the listener only
  T value_{};                         // likewise: reused, so its vectors stop growing
  Entity topic_;
  Entity reader_;  // last: created when all the listener uses is, deleted first
};

}  // namespace codrive::dds
