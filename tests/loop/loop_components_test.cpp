// The closed loop's machinery: the executor steps each component at its own rate, and a link
// delivers a message exactly its latency after it was sent; the MPC -> LLC link delays the
// LLC's targets by the fixed computation time, or by each plan's measured solve time.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "control/llc.hpp"
#include "control/llc_config.hpp"
#include "sim/car/car_params.hpp"
#include "loop/components/estimator_component.hpp"
#include "loop/components/llc_component.hpp"
#include "loop/components/plant_component.hpp"
#include "loop/executor.hpp"
#include "loop/link.hpp"
#include "loop/loop_links.hpp"
#include "support/bundled_llc.hpp"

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

TEST(Link, AFullLinkDeliversEarlyRatherThanNever) {
  Link<int> link(0.010, 3);  // room for 3 messages in flight, sent to every millisecond
  for (int k = 0; k < 50; ++k) {
    link.send(k * 1e-3, k);
    const int* got = link.receive(k * 1e-3);
    if (k >= 3) {
      ASSERT_NE(got, nullptr) << k;
      EXPECT_EQ(*got, k - 3) << k;  // the delay has shrunk to what the ring holds
    }
  }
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
    LlcComponent llc(std::make_unique<control::Llc>(config.full, codrive::testing::bundledLlcVehicle()),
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
  LinkDelays delays = loadCarParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml").delays;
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
  LinkDelays delays = loadCarParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml").delays;
  delays.mpc_computation_s = 0.0;  // not used in the measured mode
  for (const auto& [t, plan_t] : run(delays, MpcDelayMode::kMeasured, 0.012)) {
    const double newest = std::floor((t - 0.012 + 1e-9) / 0.025) * 0.025;
    if (newest < 0.0)
      EXPECT_EQ(plan_t, -1.0) << t;
    else
      EXPECT_NEAR(plan_t, newest, 1e-9) << t;
  }
}

CarParams bundledCar() { return loadCarParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml"); }

/// A stand-in controller: from t_on_s on it asks for a steering angle and drive torque.
struct StepCommand final : Component {
  Link<SteeringMessage>& steering;
  Link<TorqueMessage>& torque;
  double t_on_s;
  StepCommand(Link<SteeringMessage>& s, Link<TorqueMessage>& t, double on) : steering(s), torque(t), t_on_s(on) {}
  void step(double t_s) override {
    const bool on = t_s >= t_on_s - 1e-12;
    steering.send(t_s, SteeringMessage{t_s, on ? 0.2 : 0.0});
    TorqueMessage m{t_s, {}};
    m.torque_nm.fill(on ? 100.0 : 0.0);
    torque.send(t_s, m);
  }
};

/// Records when the plant's steering and motors first respond, the estimate's age by its stamp,
/// and how far its stamp is from the true time of the state it holds.
struct FirstResponse final : Observer {
  const LoopLinks& links;
  double steer_s = -1.0, torque_s = -1.0;
  double max_estimate_lag_s = 0.0, min_estimate_lag_s = 1e9;
  std::map<long, double> true_x_m;  ///< per millisecond of the plant's clock
  double max_stamp_error_s = 0.0;   ///< |stamp - unstamped - true time| over the moving estimates
  int matched = 0;
  double unstamped_s;
  FirstResponse(const LoopLinks& l, double unstamped) : links(l), unstamped_s(unstamped) {}
  bool observe(double t_s) override {
    const PlantReport& r = *links.truth.lastSent();
    if (steer_s < 0.0 && r.applied.steering_rad > 0.0) steer_s = t_s - 1e-3;  // applied in the tick before
    if (torque_s < 0.0 && r.applied.torque_nm[kFL] > 0.0) torque_s = t_s - 1e-3;
    true_x_m[std::lround(1e3 * r.t_s)] = r.truth.x_m;
    if (const VehicleState* e = links.estimate.lastSent()) {
      max_estimate_lag_s = std::max(max_estimate_lag_s, t_s - e->t_s);
      if (t_s > 0.05) min_estimate_lag_s = std::min(min_estimate_lag_s, t_s - e->t_s);
      // noise off: the estimate is the true state of one plant step, which one its x tells
      if (t_s > 0.15) {
        for (const auto& [ms, x] : true_x_m)
          if (x == e->x_m) {
            max_stamp_error_s = std::max(max_stamp_error_s, std::abs(e->t_s - unstamped_s - 1e-3 * ms));
            ++matched;
          }
      }
    }
    return false;
  }
};

TEST(PlantLinks, SteeringDeadTimeTorqueBusAndSensorLatencyAreTheLinksDelays) {
  for (const double unstamped_s : {0.0, 0.005, 0.01}) {
    CarParams car = bundledCar();
    car.sensors.noise_enabled = false;
    car.delays.sensors_unstamped_s = unstamped_s;
    const LinkDelays& d = car.delays;
    ASSERT_GT(d.steering_s, d.torque_bus_s);
    LoopLinks links(d, MpcDelayMode::kFixed);
    PlantComponent plant(car, 0.0, 0.0, 0.0, 1e-3, {links.steering, links.torque_bus, links.sensors, links.truth});
    EstimatorComponent estimator(car.sensors, 1, d.sensors_unstamped_s, links.sensors, links.estimate);
    StepCommand command(links.steering, links.torque_bus, 0.1);
    Executor ex(1e-3);
    ex.add(estimator, 1e-3);
    ex.add(command, 1e-3);
    ex.add(plant, 1e-3);
    FirstResponse response(links, unstamped_s);
    ex.observe(response);
    ex.run(0.3);
    EXPECT_NEAR(response.steer_s, 0.1 + d.steering_s, 1e-9);
    EXPECT_NEAR(response.torque_s, 0.1 + d.torque_bus_s, 1e-9);
    // the estimate of the state at t reaches the controllers at t + sensors_s (observed one base
    // tick after its plant step), stamped t + sensors_unstamped_s: its age by the stamp shows
    // only the rest of the latency
    EXPECT_NEAR(response.min_estimate_lag_s, d.sensors_s - unstamped_s + 1e-3, 1e-9) << unstamped_s;
    EXPECT_NEAR(response.max_estimate_lag_s, d.sensors_s - unstamped_s + 1e-3, 1e-9) << unstamped_s;
    // stamp - true time of the state it holds = sensors_unstamped_s
    EXPECT_GT(response.matched, 100) << "the moving car's estimates are found in its history";
    EXPECT_LT(response.max_stamp_error_s, 1e-9) << unstamped_s;
  }
}

}  // namespace
}  // namespace codrive::sim
