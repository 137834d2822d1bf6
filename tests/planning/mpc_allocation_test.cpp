// MPC-Curv's tick must not touch the heap once warmed up: a lap of MpcCurv::step with the
// targets made from each plan, and a lap of the component's tick that sends them. Counts the
// calls of malloc, calloc and realloc (replaced below, forwarding to glibc's own): unlike a
// count of the global operator new (qp_allocation_test) this sees Eigen's dynamic-size
// temporaries too, which take malloc directly.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "planning/mpc_curv.hpp"
#include "loop/components/mpc_component.hpp"
#include "loop/link.hpp"
#include "loop/race_setup.hpp"
#include "support/bundled_race.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// glibc's own allocator under its exported names; the sanitizers replace malloc themselves
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define CODRIVE_COUNTS_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace codrive::planning {
namespace {

namespace X = model::X;

constexpr int kWarmUpTicks = 3;  // the first ticks may size buffers

class MpcAllocation : public ::testing::Test {
 public:
  void SetUp() override {
#ifndef CODRIVE_COUNTS_MALLOC
    GTEST_SKIP() << "counts calls of glibc's malloc (not under a sanitizer)";
#endif
  }
  static void SetUpTestSuite() {
    race_ = new sim::RaceSetup(testing::preparedWithoutDeadline(testing::bundledRaceInputs()));
  }
  static void TearDownTestSuite() { delete race_; }

  /// The ticks after the warm-up that allocated: the first few as "tick i: n allocations" lines,
  /// then how many more.
  static std::string allocatingTicks(const std::vector<long>& per_tick) {
    std::ostringstream out;
    int listed = 0, more = 0;
    for (std::size_t i = kWarmUpTicks; i < per_tick.size(); ++i) {
      if (per_tick[i] == 0) continue;
      if (listed < 5) {
        out << "tick " << i << ": " << per_tick[i] << " allocations\n";
        ++listed;
      } else {
        ++more;
      }
    }
    if (more > 0) out << "and " << more << " more ticks\n";
    return out.str();
  }
  static int maxTicks() { return static_cast<int>(4.0 * race_->tro.lap_time_s * race_->mpc.rate_hz); }

  static sim::RaceSetup* race_;
};
sim::RaceSetup* MpcAllocation::race_ = nullptr;

TEST_F(MpcAllocation, StepAndTargetsDoNotAllocateOverALap) {
  const MpcSettings& settings = race_->mpc;
  ASSERT_GE(settings.sqp.linearization_threads, 2) << "the shipped configuration shares the linearisation";
  MpcCurv mpc(race_->vehicle, settings, race_->line, race_->track);
  TargetTrajectory targets;
  std::vector<long> per_tick;
  per_tick.reserve(maxTicks());
  // Open loop from a standing start: each tick starts from the last plan's own state one tick
  // on (interpolated between its first two stages), so the lap runs through the launch from
  // the line, the warm-started ticks and every corner.
  const double tick_s = 1.0 / settings.rate_hz;
  MpcEstimate e;
  int failures = 0;
  for (int i = 0; i < maxTicks() && e.s_m < race_->track->length(); ++i) {
    const long before = g_allocations.load();
    const MpcPlan& p = mpc.step(e);
    MpcCurv::targets(race_->vehicle, settings, p, targets);
    per_tick.push_back(g_allocations.load() - before);
    failures += !p.ok;
    const double w = tick_s / p.dt_s;
    e.t_s += tick_s;
    e.s_m = p.s_m[0] + w * (p.s_m[1] - p.s_m[0]);
    e.x = p.x[0] + w * (p.x[1] - p.x[0]);
  }
  ASSERT_GE(e.s_m, race_->track->length()) << "the lap did not finish in " << per_tick.size() << " ticks";
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocatingTicks(per_tick), "") << "of " << per_tick.size() << " ticks";
}

/// The component's tick, planning from the estimate as it is (the full stack) or predicting it
/// over the computation delay first (the baseline).
void componentLap(const sim::RaceSetup& race, bool predict) {
  const MpcSettings& settings = race.mpc;
  const track::ReferencePath& track = *race.track;
  // A link's message buffers take their storage on first use: one in flight, one delivered and
  // one spare fill within the warm-up ticks.
  sim::Link<VehicleState> estimates(0.0, 1);
  sim::Link<sim::PlanMessage> plans(0.0, 1);
  sim::LatencyPrediction latency;
  latency.predict = predict;
  latency.computation_s = settings.computation_delay_s;
  sim::MpcComponent component(race.vehicle, settings, race.line, race.track, estimates, plans, latency);
  std::vector<long> per_tick;
  per_tick.reserve(MpcAllocation::maxTicks());
  // As above, in the world frame: the estimate is the sent plan's pose and targets one tick on.
  const double tick_s = 1.0 / settings.rate_hz;
  VehicleState est;
  const Eigen::Vector2d p0 = track.position(0.0);
  est.x_m = p0.x();
  est.y_m = p0.y();
  est.psi_rad = track.heading(0.0);
  double s_m = 0.0;
  for (int i = 0; i < MpcAllocation::maxTicks() && s_m < track.length(); ++i) {
    est.t_s = i * tick_s;
    const long before = g_allocations.load();
    estimates.send(est.t_s, est);
    component.step(est.t_s);
    plans.receive(est.t_s);
    per_tick.push_back(g_allocations.load() - before);
    const sim::PlanMessage& m = *plans.lastSent();
    ASSERT_GE(m.plan_s_m.size(), 2u);
    const double w = tick_s / (m.targets.t_s[1] - m.targets.t_s[0]);
    auto at = [w](const std::vector<double>& v) { return v[0] + w * (v[1] - v[0]); };
    s_m = at(m.plan_s_m);
    const double n_m = at(m.plan_n_m), heading = track.heading(s_m);
    const Eigen::Vector2d centre = track.position(s_m);
    est.x_m = centre.x() - n_m * std::sin(heading);
    est.y_m = centre.y() + n_m * std::cos(heading);
    est.psi_rad = heading + at(m.plan_mu_rad);
    est.vx_mps = at(m.targets.vx_mps);
    est.r_radps = at(m.targets.r_radps);
    est.delta_rad = at(m.targets.delta_rad);
    est.ax_mps2 = at(m.targets.ax_mps2);
    est.ay_mps2 = est.vx_mps * est.r_radps;
  }
  ASSERT_GE(s_m, track.length()) << "the lap did not finish in " << per_tick.size() << " ticks";
  EXPECT_EQ(MpcAllocation::allocatingTicks(per_tick), "") << "of " << per_tick.size() << " ticks";
}

TEST_F(MpcAllocation, ComponentTickDoesNotAllocateOverALap) { componentLap(*race_, false); }
TEST_F(MpcAllocation, PredictingComponentTickDoesNotAllocateOverALap) { componentLap(*race_, true); }

}  // namespace
}  // namespace codrive::planning
