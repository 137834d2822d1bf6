// Where MPC-Curv's plan starts: the estimate as measured with F_M continued from the previous
// plan (the full stack), or predicted over the stack's latency (the paper's baseline).
#include <gtest/gtest.h>

#include <cmath>

#include "planning/mpc_start.hpp"
#include "support/bundled_vehicle.hpp"
#include "track/reference_path.hpp"

namespace codrive::planning {
namespace {

namespace X = model::X;

track::ReferencePath straight() {
  // a long thin loop: its lower side is a straight for the few metres the test drives
  std::vector<Eigen::Vector2d> c;
  for (int i = 0; i < 200; ++i) c.emplace_back(i * 1.0, 0.0);
  for (int i = 0; i < 20; ++i) c.emplace_back(200.0 + 20.0 * std::sin(3.14159265358979 * i / 20.0), 20.0 - 20.0 * std::cos(3.14159265358979 * i / 20.0));
  for (int i = 200; i > 0; --i) c.emplace_back(i * 1.0, 40.0);
  for (int i = 0; i < 20; ++i) c.emplace_back(-20.0 * std::sin(3.14159265358979 * i / 20.0), 20.0 + 20.0 * std::cos(3.14159265358979 * i / 20.0));
  return track::makeReferencePath(c, std::vector<double>(c.size(), 2.0), std::vector<double>(c.size(), 2.0), "loop");
}

MpcPlan planWithForce(double fm_first_n, double fm_second_n) {
  MpcPlan p;
  p.t0_s = 0.0;
  p.dt_s = 0.0375;
  p.u.assign(40, model::Input::Zero());
  p.x.assign(41, model::State::Zero());
  p.x[0](X::kFm) = fm_first_n;
  p.x[1](X::kFm) = fm_second_n;
  for (std::size_t k = 2; k < p.x.size(); ++k) p.x[k](X::kFm) = fm_second_n;
  return p;
}

TEST(MpcStart, TheMeasuredStateWithTheForceContinuedFromThePlan) {
  const model::VehicleParams& v = testing::bundledVehicle();
  MpcSettings settings;
  settings.time_scaling = 1.5;
  const track::ReferencePath track = straight();
  MeasuredState m;
  m.t_s = 0.99;
  m.s_m = 10.0;
  m.x << 0.2, 0.05, 12.0, 0.1, 0.02, 777.0, 0.01;  // F_M as measured is never used
  const MpcPlan prev = planWithForce(300.0, 600.0);
  const MpcEstimate first = mpcStart(v, settings, track, prev, false, 1.0, m, {});
  EXPECT_EQ(first.x(X::kFm), 0.0) << "no plan yet: no force";
  const MpcEstimate e = mpcStart(v, settings, track, prev, true, 1.0, m, {});
  // one MPC tick (1 / sigma of a stage) along the previous plan's first stage
  EXPECT_NEAR(e.x(X::kFm), 600.0 / 1.5 + 300.0 * (1.0 - 1.0 / 1.5), 1e-9);
  EXPECT_EQ(e.t_s, 1.0);
  EXPECT_EQ(e.s_m, 10.0);
  for (int i : {X::kN, X::kMu, X::kVx, X::kVy, X::kR, X::kDelta}) EXPECT_EQ(e.x(i), m.x(i)) << i;
}

TEST(MpcStart, TheBaselinePredictsFromTheStampToWhenThePlanActs) {
  model::VehicleParams v = testing::bundledVehicle();
  v.drag_coeff_ns2pm2 = 0.0;
  v.rolling_resistance_n = 0.0;
  MpcSettings settings;
  settings.time_scaling = 1.0;
  const track::ReferencePath track = straight();
  MeasuredState m;
  m.t_s = 0.98;
  m.s_m = 10.0;
  m.x << 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0;
  const MpcPlan prev = planWithForce(0.0, 0.0);  // coasting
  const MpcEstimate e = mpcStart(v, settings, track, prev, true, 1.0, m, {true, 0.02});
  // 40 ms from the stamp to when the plan acts, at 10 m/s on the straight
  EXPECT_NEAR(e.t_s, 1.02, 1e-12);
  EXPECT_NEAR(e.s_m, 10.0 + 10.0 * 0.04, 1e-6);
  EXPECT_NEAR(e.x(X::kVx), 10.0, 1e-9);
}

}  // namespace
}  // namespace codrive::planning
