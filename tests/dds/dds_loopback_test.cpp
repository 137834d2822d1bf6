// Publish and subscribe over Cyclone on the loopback interface, in the test's own domain: in one
// process the estimate at 1 kHz best effort, the targets reliable, the mission state latched for
// a reader that comes later; the estimate also from another process (dds_peer), through the
// loopback interface. The values arrive intact, with their send times and sensible latencies; a
// subscription goes safely while messages arrive.
#include <gtest/gtest.h>

#include <signal.h>    // kill
#include <spawn.h>     // posix_spawn
#include <sys/wait.h>  // waitpid
#include <unistd.h>    // environ

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dds/bindings.hpp"
#include "dds/dds_sender.hpp"
#include "dds/dds_subscription.hpp"
#include "dds/participant.hpp"
#include "loopback_domain.hpp"
#include "peer_estimates.hpp"

namespace codrive::dds {
namespace {

using Clock = std::chrono::steady_clock;

/// What a subscription's callback received, for the test's thread to wait for and read.
template <class T>
class Inbox {
 public:
  void put(double sent_s, const T& value) {
    std::lock_guard<std::mutex> lock(mutex_);
    sent_s_.push_back(sent_s);
    values_.push_back(value);
    arrived_.notify_all();
  }
  /// Waits until `count` messages are in or the timeout passed; returns how many are.
  std::size_t waitFor(std::size_t count, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    arrived_.wait_for(lock, timeout, [&] { return values_.size() >= count; });
    return values_.size();
  }
  std::vector<T> values() {
    std::lock_guard<std::mutex> lock(mutex_);
    return values_;
  }
  std::vector<double> sentTimes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return sent_s_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<T> values_;
  std::vector<double> sent_s_;
};

template <class Endpoint>
bool waitUntil(const Endpoint& endpoint, int (Endpoint::*matched)() const) {
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while ((endpoint.*matched)() == 0) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

using test::estimateNumber;
using test::kEstimateAge_s;

/// Every estimate is one of the stream, intact, in order, stamped kEstimateAge_s before its send.
void expectEstimatesIntact(const std::vector<VehicleState>& got, const std::vector<double>& sent_s, int count) {
  int last = -1;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const int k = static_cast<int>(got[i].x_m);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, count);
    EXPECT_GT(k, last) << "in order";
    last = k;
    const VehicleState expected = estimateNumber(k, sent_s[i] - kEstimateAge_s);
    EXPECT_NEAR(got[i].t_s, expected.t_s, 2e-9) << "the stamp against the send time";
    EXPECT_EQ(got[i].y_m, expected.y_m);
    EXPECT_EQ(got[i].psi_rad, expected.psi_rad);
    EXPECT_EQ(got[i].vx_mps, expected.vx_mps);
    EXPECT_EQ(got[i].vy_mps, expected.vy_mps);
    EXPECT_EQ(got[i].r_radps, expected.r_radps);
    EXPECT_EQ(got[i].ax_mps2, expected.ax_mps2);
    EXPECT_EQ(got[i].ay_mps2, expected.ay_mps2);
    EXPECT_EQ(got[i].delta_rad, expected.delta_rad);
    EXPECT_EQ(got[i].ddelta_radps, expected.ddelta_radps);
    EXPECT_EQ(got[i].omega_radps, expected.omega_radps);
  }
}

void expectSensibleLatency(const DdsSubscription<VehicleState>& subscription, std::size_t received) {
  const LatencySummary latency = subscription.latency();
  EXPECT_EQ(latency.count, received);
  EXPECT_EQ(subscription.receivedCount(), received);
  EXPECT_EQ(subscription.rejectedCount(), 0u);
  EXPECT_GE(latency.min_s, 0.0);  // one system clock: nothing arrives before it was sent
  EXPECT_LT(latency.p50_s, 10e-3);
  EXPECT_LE(latency.p50_s, latency.p99_s);
  EXPECT_LE(latency.p99_s, latency.max_s);
  ::testing::Test::RecordProperty("received", static_cast<int>(received));
  ::testing::Test::RecordProperty("latency_p50_us", static_cast<int>(latency.p50_s * 1e6));
  ::testing::Test::RecordProperty("latency_p99_us", static_cast<int>(latency.p99_s * 1e6));
}

TEST(DdsLoopback, EstimatesAt1kHzBestEffort) {
  const DdsConfig config = test::loopbackDds();
  const StampClock clock;
  const Participant drive(config), plant(config);  // two participants, as two processes have
  Inbox<VehicleState> inbox;
  DdsSubscription<VehicleState> subscription(drive, clock, [&](double sent_s, const VehicleState& x) {
    inbox.put(sent_s, x);
  });
  DdsSender<VehicleState> sender(plant, clock);
  ASSERT_TRUE(waitUntil(sender, &DdsSender<VehicleState>::matchedReaders));
  EXPECT_EQ(subscription.topicName(), "rt/" + config.topic_prefix + "state");

  constexpr int kSamples = 200;  // 0.2 s at 1 kHz
  std::vector<double> sent_at(kSamples);
  const auto start = Clock::now();
  for (int k = 0; k < kSamples; ++k) {
    std::this_thread::sleep_until(start + std::chrono::milliseconds(k));
    sent_at[k] = clock.now_s();
    sender.send(sent_at[k], estimateNumber(k, sent_at[k] - kEstimateAge_s));
  }
  inbox.waitFor(kSamples, std::chrono::seconds(1));
  EXPECT_EQ(sender.writtenCount(), static_cast<std::uint64_t>(kSamples));
  EXPECT_EQ(sender.failedCount(), 0u);

  const std::vector<VehicleState> got = inbox.values();
  const std::vector<double> sent = inbox.sentTimes();
  ASSERT_GT(got.size(), 0u);
  expectEstimatesIntact(got, sent, kSamples);
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_NEAR(sent[i], sent_at[static_cast<std::size_t>(got[i].x_m)], 1e-9) << "from the source timestamp";
  expectSensibleLatency(subscription, got.size());
}

TEST(DdsLoopback, EstimatesFromAnotherProcess) {
  const DdsConfig config = test::loopbackDds();  // in the environment the peer inherits
  const StampClock clock;
  const Participant drive(config);
  Inbox<VehicleState> inbox;
  DdsSubscription<VehicleState> subscription(drive, clock, [&](double sent_s, const VehicleState& x) {
    inbox.put(sent_s, x);
  });

  constexpr int kSamples = 200;
  std::string domain = std::to_string(config.domain_id), prefix = config.topic_prefix,
              count = std::to_string(kSamples);
  char* args[] = {const_cast<char*>(CODRIVE_DDS_PEER), domain.data(), prefix.data(), count.data(), nullptr};
  pid_t peer = 0;
  ASSERT_EQ(::posix_spawn(&peer, CODRIVE_DDS_PEER, nullptr, nullptr, args, environ), 0);
  int status = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  while (::waitpid(peer, &status, WNOHANG) == 0) {
    if (Clock::now() > deadline) {
      ::kill(peer, SIGKILL);
      ::waitpid(peer, &status, 0);
      FAIL() << "dds_peer did not finish";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "dds_peer: status " << status
                                                              << " (2: no reader matched)";

  const std::vector<VehicleState> got = inbox.values();
  ASSERT_GT(got.size(), 0u);
  expectEstimatesIntact(got, inbox.sentTimes(), kSamples);
  expectSensibleLatency(subscription, got.size());
}

TEST(DdsLoopback, TargetsReliable) {
  const DdsConfig config = test::loopbackDds();
  const StampClock clock;
  const Participant llc(config), mpc(config);
  Inbox<sim::TargetsMessage> inbox;
  DdsSubscription<sim::TargetsMessage> subscription(llc, clock, [&](double sent_s, const sim::TargetsMessage& m) {
    inbox.put(sent_s, m);
  });
  DdsSender<sim::TargetsMessage> sender(mpc, clock);
  ASSERT_TRUE(waitUntil(sender, &DdsSender<sim::TargetsMessage>::matchedReaders));
  ASSERT_TRUE(waitUntil(subscription, &DdsSubscription<sim::TargetsMessage>::matchedWriters));

  sim::TargetsMessage m;
  m.t_s = clock.now_s();
  m.cause = sim::TakeOver::kNone;
  m.computation_time_s = 0.008;
  for (int i = 0; i < 40; ++i) {
    m.targets.t_s.push_back(m.t_s + 0.0375 * i);
    m.targets.ax_mps2.push_back(0.1 * i);
    m.targets.vx_mps.push_back(12.0 + 0.05 * i);
    m.targets.r_radps.push_back(-0.01 * i);
    m.targets.delta_rad.push_back(0.003 * i);
    m.targets.ddelta_radps.push_back(0.02);
    m.targets.fm_n.push_back(50.0 * i);
    m.targets.mtv_nm.push_back(-i);
  }
  const double sent_s = m.t_s + m.computation_time_s;  // sent when the solve is done
  sender.send(sent_s, m);
  ASSERT_EQ(inbox.waitFor(1, std::chrono::seconds(2)), 1u);

  const sim::TargetsMessage got = inbox.values().front();
  EXPECT_NEAR(inbox.sentTimes().front(), sent_s, 1e-9);
  EXPECT_NEAR(got.t_s, m.t_s, 1e-9);
  EXPECT_EQ(got.emergency, m.emergency);
  EXPECT_EQ(got.cause, m.cause);
  EXPECT_EQ(got.computation_time_s, m.computation_time_s);
  ASSERT_EQ(got.targets.size(), 40u);
  for (std::size_t i = 0; i < 40; ++i) EXPECT_NEAR(got.targets.t_s[i], m.targets.t_s[i], 1e-9) << i;
  EXPECT_EQ(got.targets.ax_mps2, m.targets.ax_mps2);
  EXPECT_EQ(got.targets.vx_mps, m.targets.vx_mps);
  EXPECT_EQ(got.targets.r_radps, m.targets.r_radps);
  EXPECT_EQ(got.targets.delta_rad, m.targets.delta_rad);
  EXPECT_EQ(got.targets.ddelta_radps, m.targets.ddelta_radps);
  EXPECT_EQ(got.targets.fm_n, m.targets.fm_n);
  EXPECT_EQ(got.targets.mtv_nm, m.targets.mtv_nm);
  EXPECT_EQ(subscription.latency().count, 1u);
  EXPECT_LT(subscription.latency().max_s, 0.5);
}

TEST(DdsLoopback, ALateReaderGetsTheLatchedMissionState) {
  const DdsConfig config = test::loopbackDds();
  const StampClock clock;
  const Participant drive(config), team(config);
  DdsSender<sim::MissionStateMessage> sender(drive, clock);
  sim::MissionStateMessage state;
  state.t_s = clock.now_s();
  state.state = sim::MissionState::kDriving;
  state.laps = 3;
  sender.send(state.t_s, state);
  state.state = sim::MissionState::kFinished;
  state.cause = "ten laps";
  state.laps = 10;
  sender.send(state.t_s, state);  // keep last 1: only this one is latched

  Inbox<sim::MissionStateMessage> inbox;
  DdsSubscription<sim::MissionStateMessage> late(team, clock, [&](double sent_s, const sim::MissionStateMessage& s) {
    inbox.put(sent_s, s);
  });
  ASSERT_GE(inbox.waitFor(1, std::chrono::seconds(5)), 1u);
  const sim::MissionStateMessage got = inbox.values().back();
  EXPECT_EQ(got.state, sim::MissionState::kFinished);
  EXPECT_EQ(got.cause, "ten laps");
  EXPECT_EQ(got.laps, 10u);
  EXPECT_EQ(inbox.values().size(), 1u);
}

TEST(DdsLoopback, ASubscriptionGoesSafelyWhileMessagesArrive) {
  const DdsConfig config = test::loopbackDds();
  const StampClock clock;
  const Participant a(config), b(config);
  std::atomic<bool> stop{false};
  DdsSender<sim::MissionCommandMessage> sender(a, clock, "churn", Qos::kSensorData);
  std::thread writer([&] {
    sim::MissionCommandMessage m;
    while (!stop) {
      m.t_s = clock.now_s();
      sender.send(m.t_s, m);
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
  });
  std::atomic<std::uint64_t> received{0};
  for (int round = 0; round < 20; ++round) {
    std::vector<int> seen;  // goes right after the subscription: a call after it would write freed memory
    DdsSubscription<sim::MissionCommandMessage> subscription(
        b, clock,
        [&](double, const sim::MissionCommandMessage&) {
          seen.push_back(1);
          ++received;
        },
        "churn", Qos::kSensorData);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  stop = true;
  writer.join();
  EXPECT_GT(received, 0u);
}

}  // namespace
}  // namespace codrive::dds
