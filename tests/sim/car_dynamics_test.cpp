// The richer plant: tyre relaxation lengths, roll and pitch of the sprung mass, lifted wheels,
// load conservation, rest and real-time safety of Car::step().
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "sim/car/car.hpp"
#include "sim/car/suspension.hpp"
#include "sim/car/tyre.hpp"
#include "support/sim_test_util.hpp"

// Counts every heap allocation of this test binary (the step loops below must make none).
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace codrive::sim {
namespace {

constexpr double kG = CarParams::kGravity_mps2;

double sum(const WheelArray& a) { return a[0] + a[1] + a[2] + a[3]; }

/// Body-frame sums of the tyre forces of the last step.
void tyreForceSums(const Car& car, double& fx_n, double& fy_n, double& fy_front_n) {
  const CarOutputs& o = car.outputs();
  fx_n = fy_n = fy_front_n = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double c = std::cos(o.wheel_angle_rad[i]);
    const double s = std::sin(o.wheel_angle_rad[i]);
    fx_n += c * o.fx_n[i] - s * o.fy_n[i];
    fy_n += s * o.fx_n[i] + c * o.fy_n[i];
    if (i < 2) fy_front_n += s * o.fx_n[i] + c * o.fy_n[i];
  }
}

// --- tyre relaxation ---------------------------------------------------------------------

/// Distance rolled until the lateral force after a slip-angle step reaches 63 % of its steady
/// value, integrating the transient slip the way the car does (1 kHz).
double distanceTo63Percent(double speed_mps, double sigma_m) {
  const CarParams& p = test::defaultCar();
  const Tyre tyre(p.tyre);
  const double alpha = 0.01;  // linear range
  const double fz = p.tyre.nominal_load_n;
  const double steady = tyre.forces(0.0, alpha, fz).fy_n;
  const double target = 1.0 - std::exp(-1.0);
  double alpha_t = 0.0;
  double share_before = 0.0;
  const double h = 1e-3;
  for (int k = 1; k < 100000; ++k) {
    alpha_t += transientSlipGain(speed_mps, p.tyre.slip_speed_floor_mps, sigma_m, h) *
               (alpha - alpha_t);
    const double share = tyre.forces(0.0, alpha_t, fz).fy_n / steady;
    if (share >= target) {  // between the two samples
      const double f = (target - share_before) / (share - share_before);
      return (k - 1 + f) * h * speed_mps;
    }
    share_before = share;
  }
  return -1.0;
}

TEST(TyreRelaxation, SlipAngleStepReaches63PercentAfterAboutSigma) {
  const CarParams& p = test::defaultCar();
  for (double v : {10.0, 20.0, 40.0}) {
    for (double sigma : {p.tyre.relaxation_length_lat_m, p.tyre.relaxation_length_long_m}) {
      const double x = distanceTo63Percent(v, sigma);
      // v / (v + v_floor) of sigma: the floor adds a little at low speed
      EXPECT_GT(x, 0.85 * sigma) << v << " m/s, sigma " << sigma;
      EXPECT_LT(x, 1.02 * sigma) << v << " m/s, sigma " << sigma;
    }
  }
}

TEST(TyreRelaxation, GainIsAStableExponentialStepAtAnySpeed) {
  for (double v : {0.0, 1e-3, 1.0, 40.0, 1e3}) {
    for (double h : {1e-4, 1e-3, 1e-1}) {
      const double g = transientSlipGain(v, 1.0, 0.15, h);
      EXPECT_GT(g, 0.0);
      EXPECT_LE(g, 1.0);
      EXPECT_NEAR(g, 1.0 - std::exp(-(v + 1.0) * h / 0.15), 1e-12);
    }
  }
  EXPECT_EQ(kinematicSlipShare(0.0, 2.0), 1.0);
  EXPECT_NEAR(kinematicSlipShare(1.0, 2.0), 0.5, 1e-12);
  EXPECT_EQ(kinematicSlipShare(-2.0, 2.0), 0.0);
  EXPECT_EQ(kinematicSlipShare(30.0, 2.0), 0.0);
}

TEST(TyreRelaxation, LateralForceLagsTheSteeringAndSettlesOnTheSteadyTyre) {
  const CarParams& p = test::defaultCar();
  CarParams stiff = p;  // nearly no relaxation
  stiff.tyre.relaxation_length_lat_m = 1e-3;
  stiff.tyre.relaxation_length_long_m = 1e-3;
  Car car(p);
  Car ref(stiff);
  car.reset(0.0, 0.0, 0.0, 20.0);
  ref.reset(0.0, 0.0, 0.0, 20.0);
  ActuatorCommand cmd;
  cmd.steering_rad = 0.03;
  cmd.torque_nm.fill(40.0);
  double lag_sum = 0.0;
  for (int k = 0; k < 3000; ++k) {
    car.step(cmd);
    ref.step(cmd);
    if (k < 150) lag_sum += ref.state().r_radps - car.state().r_radps;
  }
  EXPECT_GT(lag_sum, 0.0) << "the relaxed tyre builds its force later: the yaw rate lags";
  // Steady corner: the force is the steady tyre's at the kinematic slip.
  const Tyre& tyre = car.tyre();
  const CarOutputs& o = car.outputs();
  for (int i = 0; i < 4; ++i) {
    const TyreForces steady = tyre.forces(o.slip_ratio_1[i], o.slip_angle_rad[i], o.fz_n[i]);
    EXPECT_NEAR(o.fy_n[i], steady.fy_n, 0.01 * std::abs(steady.fy_n) + 1.0) << i;
    EXPECT_NEAR(car.state().slip_angle_transient_rad[i], o.slip_angle_rad[i], 1e-4) << i;
  }
  EXPECT_NEAR(car.state().r_radps, ref.state().r_radps, 0.02 * ref.state().r_radps);
}

// --- roll, pitch and wheel loads -----------------------------------------------------------

struct Analytic {
  double front_per_wheel_n;  ///< lateral transfer onto each outer front wheel
  double rear_per_wheel_n;
};

/// Textbook steady lateral load transfer per axle: sprung part by roll stiffness share,
/// geometric part through the roll centres, unsprung part at the wheel centre.
Analytic lateralTransfer(const CarParams& p, double ay_mps2) {
  const ChassisParams& c = p.chassis;
  const SuspensionParams& s = p.suspension;
  const double ms = c.mass_kg - s.unsprung_mass_kg;
  const double hs = (c.mass_kg * c.cog_height_m - s.unsprung_mass_kg * p.wheels.radius_m) / ms;
  const double l = c.wheelbase_m();
  const double h_axis = s.roll_centre_height_front_m +
                        (s.roll_centre_height_rear_m - s.roll_centre_height_front_m) * c.lf_m / l;
  const double q = s.roll_stiffness_front_nm_per_deg /
                   (s.roll_stiffness_front_nm_per_deg + s.roll_stiffness_rear_nm_per_deg);
  const double mu_axle = 0.5 * s.unsprung_mass_kg;
  Analytic a;
  a.front_per_wheel_n = ay_mps2 *
                        (ms * (q * (hs - h_axis) + c.lr_m / l * s.roll_centre_height_front_m) +
                         mu_axle * p.wheels.radius_m) / c.track_front_m;
  a.rear_per_wheel_n = ay_mps2 *
                       (ms * ((1.0 - q) * (hs - h_axis) + c.lf_m / l * s.roll_centre_height_rear_m) +
                        mu_axle * p.wheels.radius_m) / c.track_rear_m;
  return a;
}

TEST(Suspension, SteadyCornerLoadTransferIsTheTextbookValue) {
  const CarParams& p = test::defaultCar();
  Car car(p);
  car.reset(0.0, 0.0, 0.0, 15.0);
  ActuatorCommand cmd;
  cmd.steering_rad = 0.06;
  // drive torque for the resistances at 15 m/s: about constant speed
  cmd.torque_nm.fill(0.25 * (0.7 * 225.0 + 180.0 + 40.0) * p.wheels.radius_m);
  for (int k = 0; k < 5000; ++k) car.step(cmd);
  const CarState& s = car.state();
  double fx = 0.0, fy = 0.0, fy_front = 0.0;
  tyreForceSums(car, fx, fy, fy_front);
  const double ay = fy / p.chassis.mass_kg;
  ASSERT_GT(ay, 8.0);
  ASSERT_LT(std::abs(s.roll_rate_radps), 1e-3);
  const Analytic a = lateralTransfer(p, ay);
  const double front = 0.5 * (s.fz_n[kFR] - s.fz_n[kFL]);
  const double rear = 0.5 * (s.fz_n[kRR] - s.fz_n[kRL]);
  EXPECT_NEAR(front, a.front_per_wheel_n, 0.005 * a.front_per_wheel_n);
  EXPECT_NEAR(rear, a.rear_per_wheel_n, 0.005 * a.rear_per_wheel_n);
  // All together: the lateral force times the CoG height over the track.
  const double t = p.chassis.track_front_m;
  EXPECT_NEAR((front + rear) * t, fy * p.chassis.cog_height_m, 0.005 * fy * p.chassis.cog_height_m);
  // The body rolls towards the outside (right side down in a left turn) by m_s a_y h_phi / k.
  const Suspension& susp = car.suspension();
  EXPECT_GT(s.roll_rad, 0.0);
  const double h_axis = 0.5 * (p.suspension.roll_centre_height_front_m +
                               p.suspension.roll_centre_height_rear_m);
  EXPECT_NEAR(s.roll_rad,
              susp.sprungMass_kg() * ay * (susp.sprungCogHeight_m() - h_axis) / susp.rollStiffness_nmprad(),
              0.005 * s.roll_rad);
  // About 1 deg per g: an FS car's roll gradient.
  EXPECT_GT(s.roll_rad / (ay / kG), 0.5 * 3.14159 / 180.0);
  EXPECT_LT(s.roll_rad / (ay / kG), 2.0 * 3.14159 / 180.0);
}

TEST(Suspension, SteadyAccelerationAndBrakingTransferFxHOverWheelbase) {
  const CarParams& p = test::defaultCar();
  for (double torque : {150.0, -150.0}) {
    Car car(p);
    car.reset(0.0, 0.0, 0.0, 15.0);
    ActuatorCommand cmd;
    cmd.torque_nm.fill(torque);
    for (int k = 0; k < 1000; ++k) car.step(cmd);
    const CarState& s = car.state();
    double fx = 0.0, fy = 0.0, fy_front = 0.0;
    tyreForceSums(car, fx, fy, fy_front);
    const double v = s.vx_mps;
    const double l = p.chassis.wheelbase_m();
    const double downforce = car.outputs().downforce_n;
    const double static_front = p.chassis.mass_kg * kG * p.chassis.lr_m / l +
                                p.aero.balance_front_1 * downforce;
    const double transfer = s.fz_n[kFL] + s.fz_n[kFR] - static_front;
    const double expected = -fx * p.chassis.cog_height_m / l;
    EXPECT_NEAR(transfer, expected, 0.01 * std::abs(expected)) << torque << " N m at " << v;
    // accelerating: nose up (pitch < 0); braking: nose down
    EXPECT_EQ(s.pitch_rad > 0.0, torque < 0.0) << torque;
    EXPECT_NEAR(s.fz_n[kFL], s.fz_n[kFR], 1e-9);
  }
}

TEST(Suspension, TotalLoadIsWeightPlusDownforceEveryStep) {
  const CarParams& p = test::defaultCar();
  Car car(p);
  car.reset(0.0, 0.0, 0.0, 0.0);
  ActuatorCommand cmd;
  for (int k = 0; k < 8000; ++k) {
    const double t = k * 1e-3;
    cmd.torque_nm.fill(t < 3.0 ? 375.0 : -300.0);  // launch, then regenerative braking
    cmd.steering_rad = t > 1.0 ? 0.25 * std::sin(3.0 * t) : 0.0;  // weaving, a wheel may lift
    car.step(cmd);
    const double expected = p.chassis.mass_kg * kG + car.outputs().downforce_n;
    ASSERT_NEAR(sum(car.state().fz_n), expected, 1e-9 * expected) << k;
    for (double f : car.state().fz_n) ASSERT_GE(f, 0.0) << k;
  }
}

TEST(Suspension, LiftedWheelIsCarriedByTheOtherThree) {
  CarParams p = test::defaultCar();
  p.chassis.cog_height_m = 0.5;  // a tall car, stiff at the front, tips onto three wheels
  p.suspension.roll_stiffness_front_nm_per_deg = 600.0;
  p.suspension.roll_stiffness_rear_nm_per_deg = 100.0;
  Car car(p);
  const double fy = 1.1 * p.chassis.mass_kg * kG;  // left turn, below the rollover at 1.2 g
  const WheelArray fz = car.steadyWheelLoads_n(10.0, 0.0, fy);
  const double downforce = p.aero.lift_coeff_ns2pm2 * 100.0;
  EXPECT_EQ(fz[kFL], 0.0);
  for (double f : fz) EXPECT_GE(f, 0.0);
  EXPECT_NEAR(sum(fz), p.chassis.mass_kg * kG + downforce, 1e-9);
  // Roll moment of the loads still balances F_y h (three wheels: statically determinate).
  const double t = p.chassis.track_front_m;
  const double roll_moment = 0.5 * t * (fz[kFR] + fz[kRR] - fz[kFL] - fz[kRL]);
  EXPECT_NEAR(roll_moment, fy * p.chassis.cog_height_m, 1e-6 * fy);

  // The warp mode itself: sum, roll and pitch moment unchanged, the lifted wheel at zero.
  WheelArray raw{-120.0, 1400.0, 300.0, 900.0};
  const double tr = 1.2 / 1.1;
  WheelArray out = raw;
  redistributeLiftedWheels(out, tr);
  EXPECT_EQ(out[kFL], 0.0);
  EXPECT_NEAR(sum(out), sum(raw), 1e-9);
  auto roll = [&](const WheelArray& f) { return 1.2 * (f[kFR] - f[kFL]) + 1.1 * (f[kRR] - f[kRL]); };
  auto pitch = [&](const WheelArray& f) { return f[kFL] + f[kFR] - f[kRL] - f[kRR]; };
  EXPECT_NEAR(roll(out), roll(raw), 1e-9);
  EXPECT_NEAR(pitch(out), pitch(raw), 1e-9);
  // Two wheels up: cut and scaled, the sum kept.
  WheelArray tip{-300.0, 1500.0, -50.0, 800.0};
  const double total = sum(tip);
  redistributeLiftedWheels(tip, 1.0);
  for (double f : tip) EXPECT_GE(f, 0.0);
  EXPECT_NEAR(sum(tip), total, 1e-9);

  // In motion: the tall car on a tightening circle lifts its inner front wheel, loads stay
  // non-negative and the sum exact.
  car.reset(0.0, 0.0, 0.0, 14.0);
  ActuatorCommand cmd;
  cmd.torque_nm.fill(50.0);
  bool lifted = false;
  for (int k = 0; k < 4000; ++k) {
    cmd.steering_rad = std::min(0.3, 1e-4 * k);
    car.step(cmd);
    const CarState& s = car.state();
    lifted = lifted || s.fz_n[kFL] == 0.0;
    for (double f : s.fz_n) ASSERT_GE(f, 0.0);
    ASSERT_NEAR(sum(s.fz_n), p.chassis.mass_kg * kG + car.outputs().downforce_n, 1e-6);
    ASSERT_TRUE(std::isfinite(s.vx_mps) && std::isfinite(s.roll_rad));
  }
  EXPECT_TRUE(lifted);
}

TEST(Suspension, ModesAreFormulaStudentTypical) {
  const Suspension susp(test::defaultCar());
  EXPECT_GT(susp.rollFrequency_hz(), 3.0);
  EXPECT_LT(susp.rollFrequency_hz(), 5.0);
  EXPECT_GT(susp.pitchFrequency_hz(), 2.5);
  EXPECT_LT(susp.pitchFrequency_hz(), 4.0);
}

TEST(Suspension, RollStepSettlesWithoutOvershootingMuch) {
  // 0.7 damping: a step in lateral force overshoots the steady roll by about 5 %.
  const CarParams& p = test::defaultCar();
  Suspension susp(p);
  SuspensionLoad load;
  susp.reset(load);
  load.tyre_fy_sum_n = 2000.0;
  const double steady = susp.steadyRoll_rad(load);
  double peak = 0.0;
  for (int k = 0; k < 2000; ++k) {
    susp.step(load, 1e-3);
    peak = std::max(peak, susp.roll_rad());
  }
  EXPECT_NEAR(susp.roll_rad(), steady, 1e-6 * steady);
  EXPECT_GT(peak, steady * 1.01);
  EXPECT_LT(peak, steady * 1.08);
  // Large steps stay stable (backward Euler).
  Suspension coarse(p);
  coarse.reset(SuspensionLoad{});
  for (int k = 0; k < 200; ++k) coarse.step(load, 0.1);
  EXPECT_NEAR(coarse.roll_rad(), steady, 1e-6 * steady);
}

// --- rest, stability, real-time safety -------------------------------------------------------

TEST(CarDynamics, StopThenRestHasNoDriftOrOscillation) {
  CarParams p = test::defaultCar();
  p.powertrain.hydraulic_brakes = true;
  Car car(p);
  car.reset(0.0, 0.0, 0.0, 12.0);
  ActuatorCommand brake;
  brake.brake_pressure_pa = 6e6;
  for (int k = 0; k < 4000; ++k) car.step(brake);
  ASSERT_NEAR(car.state().vx_mps, 0.0, 1e-3);
  const CarState at_stop = car.state();
  const ActuatorCommand idle;
  for (int k = 0; k < 10000; ++k) car.step(idle);
  const CarState& s = car.state();
  EXPECT_NEAR(s.x_m, at_stop.x_m, 1e-3);
  EXPECT_NEAR(s.vx_mps, 0.0, 1e-6);
  EXPECT_NEAR(s.pitch_rad, 0.0, 1e-6);
  EXPECT_NEAR(s.pitch_rate_radps, 0.0, 1e-6);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.omega_radps[i], 0.0, 1e-6);
}

TEST(CarDynamics, StableAt40mpsAndAtStandstillLaunch) {
  const CarParams& p = test::defaultCar();
  Car fast(p);
  fast.reset(0.0, 0.0, 0.0, 40.0);
  ActuatorCommand cmd;
  for (int k = 0; k < 5000; ++k) {
    cmd.steering_rad = 0.04 * std::sin(6.0 * k * 1e-3);
    cmd.torque_nm.fill(150.0 + 100.0 * std::sin(11.0 * k * 1e-3));
    fast.step(cmd);
    ASSERT_TRUE(std::isfinite(fast.state().vx_mps) && std::isfinite(fast.state().roll_rad)) << k;
    for (double f : fast.outputs().fx_n) ASSERT_LT(std::abs(f), 5000.0) << k;
  }
  EXPECT_GT(fast.state().vx_mps, 25.0);
  // Full torque from rest, 1 ms steps: the wheels spin up without oscillating back.
  Car launch(p);
  launch.reset(0.0, 0.0, 0.0, 0.0);
  cmd = ActuatorCommand{};
  cmd.torque_nm.fill(375.0);
  for (int k = 0; k < 1500; ++k) {
    launch.step(cmd);
    for (double w : launch.state().omega_radps) ASSERT_GE(w, 0.0) << k;
    ASSERT_GE(launch.outputs().ax_mps2, -1.0) << k;
  }
  EXPECT_GT(launch.state().vx_mps, 15.0);
}

TEST(CarDynamics, StepNeverAllocatesOrThrows) {
  const CarParams& p = test::defaultCar();
  Car car(p);
  car.reset(0.0, 0.0, 0.0, 0.0);
  ActuatorCommand cmd;
  auto drive = [&car, &cmd]() {
    for (int k = 0; k < 6000; ++k) {
      cmd.steering_rad = 0.4 * std::sin(2.0 * k * 1e-3);
      cmd.torque_nm.fill(k % 1000 < 500 ? 375.0 : -375.0);
      if (k == 3000) cmd.torque_nm = {NAN, INFINITY, -1e9, 1e9};
      if (k == 3001) cmd.torque_nm.fill(0.0);
      car.step(cmd, k % 97 == 0 ? 5e-3 : 1e-3);
    }
  };
  const long before = g_allocations.load();
  EXPECT_NO_THROW(drive());
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(car.state().x_m));
}

}  // namespace
}  // namespace codrive::sim
