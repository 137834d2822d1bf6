// The thread-safe link: one sender thread, readers on others, each reader on its own clock with
// the link's latency, never a torn message.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <thread>

#include "realtime/shared_link.hpp"

namespace codrive::rt {
namespace {

struct Block {
  std::array<double, 64> values{};  // all equal in a whole message
};

TEST(SharedLink, EachReaderSeesTheLatencyOnItsOwnClock) {
  SharedLink<double> link(0.01, 16);
  sim::Receiver<double>& a = link.addReader();
  sim::Receiver<double>& b = link.addReader();
  link.prime(-1.0);
  link.send(0.0, 1.0);
  link.send(0.005, 2.0);
  EXPECT_EQ(*a.receive(0.009), -1.0);
  EXPECT_EQ(*a.receive(0.012), 1.0);
  EXPECT_EQ(*b.receive(0.02), 2.0);  // b is further on: it gets the newest
  EXPECT_EQ(*a.receive(0.02), 2.0);
  EXPECT_EQ(a.deliveredCount(), 2u);
}

TEST(SharedLink, ReadersOnOtherThreadsNeverSeeATornMessage) {
  SharedLink<Block> link(0.0, 4);
  sim::Receiver<Block>& r1 = link.addReader();
  sim::Receiver<Block>& r2 = link.addReader();
  std::atomic<bool> done{false};
  std::atomic<int> torn{0}, seen{0};
  auto read = [&](sim::Receiver<Block>& r) {
    while (!done.load()) {
      if (const Block* m = r.receive(1e9)) {
        for (double v : m->values)
          if (v != m->values[0]) ++torn;
        ++seen;
      }
    }
  };
  std::thread t1(read, std::ref(r1)), t2(read, std::ref(r2));
  // send until both readers have read a good many (their threads may start late on a loaded machine)
  Block m;
  for (int i = 0; i < 20000000 && seen.load() < 20000; ++i) {
    m.values.fill(static_cast<double>(i));
    link.send(1e-6 * i, m);
  }
  done = true;
  t1.join();
  t2.join();
  EXPECT_EQ(torn.load(), 0);
  EXPECT_GE(seen.load(), 20000);
}

}  // namespace
}  // namespace codrive::rt
