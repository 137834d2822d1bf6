// Torque split: exact total and yaw moment inside the limits, load-proportional axle sharing,
// wheel limits with the documented priority.
#include <gtest/gtest.h>

#include <cmath>

#include "control/llc_vehicle.hpp"
#include "control/normal_load_estimator.hpp"
#include "control/torque_allocator.hpp"
#include "support/bundled_llc.hpp"

namespace codrive::control {
namespace {

const LlcVehicle kCar = testing::bundledLlcVehicle();
const WheelGeometry kGeometry = kCar.geometry();
const double kRadius = kCar.wheel_radius_m;

/// Yaw moment written out from the wheel forces, front ones rotated by delta (independent of
/// the allocator's own arm computation).
double momentFromForces(const WheelArray& tau, double delta) {
  const double x[4] = {kGeometry.lf_m, kGeometry.lf_m, -kGeometry.lr_m, -kGeometry.lr_m};
  const double half = 0.5 * kGeometry.track_width_m;
  const double y[4] = {half, -half, half, -half};
  double m = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double heading = i < 2 ? delta : 0.0;
    const double fx = tau[i] / kRadius * std::cos(heading);
    const double fy = tau[i] / kRadius * std::sin(heading);
    m += x[i] * fy - y[i] * fx;
  }
  return m;
}

WheelArray limits(double v) { return WheelArray{v, v, v, v}; }

struct Case {
  double total, moment, delta, ax, ay;
};

TEST(TorqueAllocator, MeetsTotalAndMomentExactlyInsideTheLimits) {
  const TorqueAllocator allocator(kGeometry, kRadius);
  const Case cases[] = {{400.0, 300.0, 0.0, 0.0, 0.0},     {800.0, -500.0, 0.0, 4.0, 0.0},
                        {600.0, 400.0, 0.25, 2.0, 12.0},   {-500.0, 250.0, -0.4, -8.0, -10.0},
                        {0.0, 600.0, 0.5, 0.0, 15.0},      {1000.0, 0.0, 0.3, 5.0, 5.0}};
  for (const Case& c : cases) {
    const WheelArray fz = normalLoads_n(kCar, 15.0, c.ax, c.ay, 0.02);
    const TorqueAllocation a =
        allocator.allocate(c.total, c.moment, fz, c.delta, limits(-375.0), limits(375.0));
    ASSERT_FALSE(a.limited);
    const WheelArray& t = a.torque_nm;
    EXPECT_NEAR(t[0] + t[1] + t[2] + t[3], c.total, 1e-9);
    EXPECT_NEAR(momentFromForces(t, c.delta), c.moment, 1e-9);
    EXPECT_NEAR(a.yaw_moment_nm, c.moment, 1e-9);
    // Structure of the paper: tau = tau' + [dF, -dF, dR, -dR].
    EXPECT_NEAR(t[kFL] - a.base_torque_nm[kFL], a.delta_front_nm, 1e-9);
    EXPECT_NEAR(t[kFR] - a.base_torque_nm[kFR], -a.delta_front_nm, 1e-9);
    EXPECT_NEAR(t[kRL] - a.base_torque_nm[kRL], a.delta_rear_nm, 1e-9);
    EXPECT_NEAR(t[kRR] - a.base_torque_nm[kRR], -a.delta_rear_nm, 1e-9);
    double fz_sum = fz[0] + fz[1] + fz[2] + fz[3];
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(a.base_torque_nm[i], c.total * fz[i] / fz_sum, 1e-9);
  }
}

TEST(TorqueAllocator, PositiveYawMomentPutsMoreTorqueOnTheRightWheels) {
  const TorqueAllocator allocator(kGeometry, kRadius);
  const WheelArray fz = normalLoads_n(kCar, 10.0, 0.0, 0.0, 0.02);
  const TorqueAllocation a = allocator.allocate(0.0, 200.0, fz, 0.0, limits(-375), limits(375));
  EXPECT_GT(a.torque_nm[kFR], a.torque_nm[kFL]);
  EXPECT_GT(a.torque_nm[kRR], a.torque_nm[kRL]);
  EXPECT_LT(a.delta_front_nm, 0.0);  // paper's pattern: + adds on the left
}

TEST(TorqueAllocator, MoreLoadedAxleTakesMoreOfTheYawMoment) {
  const TorqueAllocator allocator(kGeometry, kRadius);
  // Accelerating: load moves to the rear.
  WheelArray fz = normalLoads_n(kCar, 10.0, 8.0, 0.0, 0.02);
  TorqueAllocation a = allocator.allocate(600.0, 300.0, fz, 0.0, limits(-375), limits(375));
  EXPECT_GT(std::abs(a.delta_rear_nm), std::abs(a.delta_front_nm));
  const double rear_share = (fz[kRL] + fz[kRR]) / (fz[0] + fz[1] + fz[2] + fz[3]);
  EXPECT_NEAR(a.delta_rear_nm / (a.delta_front_nm + a.delta_rear_nm), rear_share, 1e-12);
  // Braking: the front axle does more.
  fz = normalLoads_n(kCar, 10.0, -8.0, 0.0, 0.02);
  a = allocator.allocate(-600.0, 300.0, fz, 0.0, limits(-375), limits(375));
  EXPECT_GT(std::abs(a.delta_front_nm), std::abs(a.delta_rear_nm));
}

TEST(TorqueAllocator, RespectsWheelLimitsKeepingTheMomentFirst) {
  const TorqueAllocator allocator(kGeometry, kRadius);
  const WheelArray fz = normalLoads_n(kCar, 15.0, 6.0, 10.0, 0.02);
  // Full throttle plus a yaw moment: together infeasible (all wheels would need 375 N m).
  const TorqueAllocation a = allocator.allocate(1500.0, 400.0, fz, 0.1, limits(-375), limits(375));
  EXPECT_TRUE(a.limited);
  for (double t : a.torque_nm) {
    EXPECT_LE(t, 375.0 + 1e-9);
    EXPECT_GE(t, -375.0 - 1e-9);
  }
  EXPECT_NEAR(momentFromForces(a.torque_nm, 0.1), 400.0, 1.0);  // moment kept (priority 1)
  EXPECT_LT(a.total_nm, 1500.0);                                 // total gives way
  EXPECT_GT(a.total_nm, 1100.0);                                 // ...but only as needed
}

TEST(TorqueAllocator, OneLimitedWheelIsCompensatedByTheOthers) {
  const TorqueAllocator allocator(kGeometry, kRadius);
  const WheelArray fz = normalLoads_n(kCar, 15.0, 0.0, 0.0, 0.02);
  WheelArray upper = limits(375.0);
  upper[kRR] = 100.0;  // a power-limited (fast-spinning) wheel
  const TorqueAllocation a = allocator.allocate(800.0, 100.0, fz, 0.0, limits(-375), upper);
  EXPECT_TRUE(a.limited);
  EXPECT_LE(a.torque_nm[kRR], 100.0 + 1e-9);
  EXPECT_NEAR(a.total_nm, 800.0, 1e-3);                         // both still met: feasible
  EXPECT_NEAR(momentFromForces(a.torque_nm, 0.0), 100.0, 1e-3);
}

TEST(TorqueAllocator, NonFiniteInputsGiveFiniteTorques) {
  const TorqueAllocator allocator(kGeometry, kRadius);
  const WheelArray bad_fz{NAN, 400.0, 400.0, 400.0};
  const TorqueAllocation a = allocator.allocate(NAN, 100.0, bad_fz, 0.0, limits(-375), limits(375));
  for (double t : a.torque_nm) EXPECT_TRUE(std::isfinite(t));
  EXPECT_NEAR(a.total_nm, 0.0, 1e-9);
}

TEST(NormalLoads, StaticAeroAndTransfer) {
  const LlcVehicle car = testing::bundledLlcVehicle();
  const double m = car.mass_kg, h = car.cog_height_m;
  WheelArray fz = normalLoads_n(car, 0.0, 0.0, 0.0, 0.02);
  // a 50/50 weight split (lf = lr): a quarter of the weight on each wheel at rest
  ASSERT_DOUBLE_EQ(car.lf_m, car.lr_m);
  for (double f : fz) EXPECT_NEAR(f, m * 9.81 / 4.0, 1e-9);
  fz = normalLoads_n(car, 20.0, 5.0, 10.0, 0.02);
  const double sum = fz[0] + fz[1] + fz[2] + fz[3];
  EXPECT_NEAR(sum, m * 9.81 + car.lift_coeff_ns2pm2 * 400.0, 1e-9);  // transfers conserve the total
  const double long_transfer = m * 5.0 * h / car.wheelbase_m();
  EXPECT_NEAR((fz[kRL] + fz[kRR]) - (fz[kFL] + fz[kFR]), 2.0 * long_transfer, 1e-9);
  const double lat_transfer = m * 10.0 * h / car.track_width_m;
  EXPECT_NEAR((fz[kFR] + fz[kRR]) - (fz[kFL] + fz[kRL]), 2.0 * lat_transfer, 1e-9);
  // Extreme lateral acceleration: inner wheels floored, never negative.
  fz = normalLoads_n(car, 5.0, 0.0, 60.0, 0.02);
  EXPECT_GT(fz[kFL], 0.0);
  EXPECT_GT(fz[kRL], 0.0);
}

TEST(NormalLoadEstimator, FiltersTheMeasuredAccelerations) {
  const LlcVehicle car = testing::bundledLlcVehicle();
  NormalLoadEstimator estimator({0.02, 0.02}, car);
  estimator.update(10.0, 0.0, 0.0, 0.0);
  // A step in a_x: after one filter time constant about 63 % of the transfer has appeared.
  for (int k = 0; k < 4; ++k) estimator.update(10.0, 6.0, 0.0, 0.005);
  const WheelArray filtered = estimator.loads_n();
  const WheelArray none = normalLoads_n(car, 10.0, 0.0, 0.0, 0.02);
  const WheelArray full = normalLoads_n(car, 10.0, 6.0, 0.0, 0.02);
  const double fraction = (filtered[kRL] - none[kRL]) / (full[kRL] - none[kRL]);
  EXPECT_NEAR(fraction, 1.0 - std::pow(0.02 / 0.025, 4), 1e-12);
  // Non-finite measurement keeps the last estimate.
  estimator.update(10.0, NAN, 0.0, 0.005);
  EXPECT_DOUBLE_EQ(estimator.loads_n()[kRL], filtered[kRL]);
}

}  // namespace
}  // namespace codrive::control
