// The closed loop's machinery: the executor steps each component at its own rate, and a link
// delivers a message exactly its latency after it was sent; the MPC -> LLC link delays the
// LLC's targets by the fixed computation time, or by each plan's measured solve time.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "control/llc.hpp"
#include "control/llc_config.hpp"
#include "sim/closed_loop/components/llc_component.hpp"
#include "sim/closed_loop/executor.hpp"
#include "sim/closed_loop/link.hpp"
#include "sim/closed_loop/loop_links.hpp"

namespace codrive::sim {
namespace {

struct Counter final : Component {
  int steps = 0;
  double last_t_s = -1.0;
  void step(double t_s) override {
    ++steps;
    last_t_s = t_s;
  }
};

TEST(Executor, StepsEachComponentAtItsRate) {
  Executor ex(1e-3);
  Counter plant, llc, mpc;
  ex.add(mpc, 1.0 / 40.0);
  ex.add(llc, 5e-3);
  ex.add(plant, 1e-3);
  const double t_end = ex.run(1.0 - 1e-6);  // base ticks at t = 0 ... 0.999 s
  EXPECT_NEAR(t_end, 1.0, 1e-12);
  EXPECT_EQ(plant.steps, 1000);
  EXPECT_EQ(llc.steps, 200);
  EXPECT_EQ(mpc.steps, 40);
  EXPECT_NEAR(mpc.last_t_s, 0.975, 1e-12);
}

struct StopAt final : Observer {
  double t_stop_s;
  int calls = 0;
  explicit StopAt(double t) : t_stop_s(t) {}
  bool observe(double t_s) override {
    ++calls;
    return t_s >= t_stop_s - 1e-12;
  }
};

TEST(Executor, ObserversSeeEveryBaseTickAndMayEndTheRun) {
  Executor ex(1e-3);
  Counter c;
  StopAt stop(0.25);
  ex.add(c, 1e-3);
  ex.observe(stop);
  EXPECT_NEAR(ex.run(10.0), 0.25, 1e-12);
  EXPECT_EQ(stop.calls, 250);
  EXPECT_EQ(c.steps, 250);
}

TEST(Link, MessageArrivesOneLatencyLater) {
  Link<int> link(0.02, 30);
  EXPECT_EQ(link.receive(0.0), nullptr);  // nothing sent, nothing primed
  for (int k = 0; k <= 100; ++k) {
    const double t = k * 1e-3;
    link.send(t, k);
    const int* got = link.receive(t);
    if (k < 20) {
      EXPECT_EQ(got, nullptr) << k;
    } else {
      ASSERT_NE(got, nullptr) << k;
      EXPECT_EQ(*got, k - 20) << k;  // sent 20 ms ago
    }
    EXPECT_EQ(*link.lastSent(), k);
  }
}

TEST(Link, PrimedValueStandsInAndZeroLatencyPassesThrough) {
  Link<double> link(0.0, 2);
  link.prime(-1.0);
  EXPECT_EQ(*link.receive(0.0), -1.0);
  link.send(0.001, 3.0);
  EXPECT_EQ(*link.receive(0.0), -1.0);  // not yet: sent at 1 ms
  EXPECT_EQ(*link.receive(0.001), 3.0);
}

TEST(Link, LatencyPerMessageKeepsTheOrder) {
  // the latency of each message is its own field (the measured mode of the MPC link)
  struct Msg {
    int id;
    double latency_s;
  };
  Link<Msg> link([](const Msg& m) { return m.latency_s; }, 8);
  link.send(0.0, {1, 0.012});
  link.send(0.005, {2, 0.001});  // would arrive at 6 ms, but not before message 1 (12 ms)
  EXPECT_EQ(link.receive(0.011), nullptr);
  EXPECT_EQ(link.receive(0.012)->id, 2);
  EXPECT_EQ(link.deliveredCount(), 2u);
}

/// The real LLC behind the MPC link of the loop: which targets it uses at each 200 Hz tick.
class LlcBehindMpcLink : public ::testing::Test {
 protected:
  struct Planner final : Component {
    Link<TargetsMessage>& out;
    double solve_time_s;
    explicit Planner(Link<TargetsMessage>& l, double solve) : out(l), solve_time_s(solve) {}
    void step(double t_s) override {
      // each plan: a constant yaw rate that names the tick it was made at
      TargetsMessage m;
      m.t_s = t_s;
      m.computation_time_s = solve_time_s;
      TargetTrajectory& tr = m.targets;
      for (int k = 0; k <= 40; ++k) {
        tr.t_s.push_back(t_s + 0.0375 * k);
        tr.ax_mps2.push_back(0.0);
        tr.vx_mps.push_back(10.0);
        tr.r_radps.push_back(1.0 + t_s);
        tr.delta_rad.push_back(0.0);
        tr.ddelta_radps.push_back(0.0);
      }
      out.send(t_s, m);
    }
  };

  /// Runs 0.1 s; returns, for each LLC tick, the MPC tick time its targets came from (-1: none).
  std::vector<std::pair<double, double>> run(const LinkDelays& delays, MpcDelayMode mode, double solve_s) {
    LoopLinks links(delays, mode);
    VehicleState standing;
    standing.vx_mps = 10.0;
    links.estimate.prime(standing);
    const control::LlcConfig config = control::loadLlcConfig(std::string(CODRIVE_DATA_DIR) + "/config/llc.yaml");
    LlcComponent llc(std::make_unique<control::Llc>(config.full, control::LlcVehicle{}),
                     {links.targets, links.estimate, links.steering, links.torque_request, links.llc_report});
    Planner planner(links.targets, solve_s);
    Executor ex(1e-3);
    ex.add(planner, 0.025);
    ex.add(llc, 0.005);
    struct Record final : Observer {
      const Link<LlcReport>& reports;
      std::uint64_t seen = 0;
      std::vector<std::pair<double, double>> rows;
      explicit Record(const Link<LlcReport>& r) : reports(r) {}
      bool observe(double) override {
        if (reports.sentCount() == seen) return false;
        seen = reports.sentCount();
        const LlcReport& r = *reports.lastSent();
        const double plan_t = r.diagnostics.fallback ? -1.0 : r.diagnostics.targets.r_radps - 1.0;
        rows.emplace_back(r.t_s, plan_t);
        return false;
      }
    } record(links.llc_report);
    ex.observe(record);
    ex.run(0.1 - 1e-6);
    return record.rows;
  }
};

TEST_F(LlcBehindMpcLink, FixedDelayTheTargetsChangeOnlyOneComputationTimeAfterTheMpcTick) {
  LinkDelays delays;
  delays.mpc_computation_s = 0.010;
  for (const auto& [t, plan_t] : run(delays, MpcDelayMode::kFixed, 0.0)) {
    // the newest plan whose tick lies at least 10 ms back
    const double newest = std::floor((t - 0.010 + 1e-9) / 0.025) * 0.025;
    if (newest < 0.0)
      EXPECT_EQ(plan_t, -1.0) << t;  // no plan has arrived: the LLC's slow-down
    else
      EXPECT_NEAR(plan_t, newest, 1e-9) << t;
  }
}

TEST_F(LlcBehindMpcLink, MeasuredDelayUsesEachPlansSolveTime) {
  LinkDelays delays;
  delays.mpc_computation_s = 0.0;  // not used in the measured mode
  for (const auto& [t, plan_t] : run(delays, MpcDelayMode::kMeasured, 0.012)) {
    const double newest = std::floor((t - 0.012 + 1e-9) / 0.025) * 0.025;
    if (newest < 0.0)
      EXPECT_EQ(plan_t, -1.0) << t;
    else
      EXPECT_NEAR(plan_t, newest, 1e-9) << t;
  }
}

}  // namespace
}  // namespace codrive::sim
