#include "sim/closed_loop/car_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "control/baseline_llc.hpp"
#include "control/llc.hpp"
#include "control/llc_config.hpp"
#include "control/motor_controller.hpp"
#include "control/wheel_geometry.hpp"
#include "planning/emergency_planner.hpp"
#include "planning/mpc_curv.hpp"
#include "sim/car/car.hpp"
#include "sim/car/estimator.hpp"

namespace codrive::sim {

namespace X = model::X;
namespace U = model::U;

namespace {

control::LlcVehicle nominalVehicle(const model::VehicleParams& p) {
  // what the controllers know of the car: the planning model's data
  control::LlcVehicle v;
  v.mass_kg = p.mass_kg;
  v.lf_m = p.lf_m;
  v.lr_m = p.lr_m;
  v.track_width_m = p.track_width_m;
  v.cog_height_m = p.cog_height_m;
  v.wheel_radius_m = p.wheel_radius_m;
  v.wheel_inertia_kgm2 = p.wheel_inertia_kgm2;
  v.lift_coeff_ns2pm2 = p.lift_coeff_ns2pm2;
  v.drag_coeff_ns2pm2 = p.drag_coeff_ns2pm2;
  v.rolling_resistance_n = p.rolling_resistance_n;
  v.torque_max_nm = p.fm_max_n * p.wheel_radius_m / 2.0;
  v.power_max_w = p.motor_power_max_w;
  v.delta_max_rad = p.delta_max_rad;
  return v;
}

/// Largest predicted excess over the track edges in the first stages of a plan.
double predictedExcess(const model::VehicleParams& p, const planning::MpcPlan& plan, const track::ReferencePath& track,
                       int stages) {
  double worst = 0.0;
  for (int k = 0; k < std::min<int>(stages, plan.x.size()); ++k) {
    const double s = plan.s_m[k];
    const model::ConstraintsT<double> g =
        model::pathConstraints(p, plan.x[k], model::PathPoint{track.curvature(s), track.widthLeft(s), track.widthRight(s)});
    for (int i = model::G::kLeftPlus; i <= model::G::kRightMinus; ++i) worst = std::max(worst, g(i));
  }
  return worst;
}

}  // namespace

RunSummary runOnCar(const RaceSetup& race, const CarLoopFiles& files, const LoopOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  const model::VehicleParams& p = race.vehicle;
  const bool baseline = opt.stack == "baseline";

  CarParams car_params = loadCarParams(files.vehicle_file);
  car_params.sensors.noise_enabled = opt.noise;
  Car car(car_params);
  Estimator estimator(car_params.sensors, opt.seed);

  const control::LlcConfig llc_config = control::loadLlcConfig(files.llc_file);
  const control::LlcVehicle nominal = nominalVehicle(p);
  std::unique_ptr<control::LowLevelController> llc;
  if (baseline)
    llc = std::make_unique<control::BaselineLlc>(llc_config.baseline, nominal);
  else
    llc = std::make_unique<control::Llc>(llc_config.full, nominal);
  control::MotorController motors(control::withVehicle(llc_config.motor, nominal));

  planning::MpcSettings mpc_settings = race.mpc;
  mpc_settings.torque_vectoring = !baseline;
  planning::MpcCurv mpc(p, mpc_settings, race.line, race.track);
  const planning::EmergencyPlanner emergency(p);

  RunSummary sum;
  sum.stack = opt.stack;
  sum.track = race.track_name;
  sum.plant = "car";
  sum.tro_lap_time_s = race.tro.lap_time_s;

  const Eigen::Vector2d p0 = race.track->position(0.0);
  car.reset(p0.x(), p0.y(), race.track->heading(0.0), 0.0);
  LapMonitor laps(*race.track, race.track_margin_m, p.corner_length_m, p.corner_width_m);

  const double dt = 1e-3;
  const int per_llc = 5, per_mpc = static_cast<int>(std::lround(1.0 / (mpc_settings.rate_hz * dt)));
  const double t_max = 60.0 + 4.0 * opt.laps * std::max(race.tro.lap_time_s, 5.0);
  std::vector<double> mpc_times, llc_times;
  double s_est = 0.0;
  ActuatorCommand request{}, command{};
  const planning::MpcPlan* plan = nullptr;
  double emergency_until = -1.0;
  bool in_emergency = false;
  double yaw_err2 = 0.0, yaw_ref2 = 0.0;
  long yaw_samples = 0;
  long slip_samples = 0, slip_inside = 0;
  const double slip_hi = llc_config.motor.slip_ratio_max_1, slip_lo = llc_config.motor.slip_ratio_min_1;
  double t = 0.0;
  laps.update(0.0, p0.x(), p0.y(), race.track->heading(0.0));
  estimator.record(car.truth());

  for (long step = 0;; ++step) {
    t = step * dt;
    const VehicleState est = estimator.estimate();
    if (step % per_mpc == 0) {
      const track::FrenetPose f = race.track->project(est.x_m, est.y_m, est.psi_rad, s_est);
      s_est = f.s_m;
      planning::MpcEstimate e;
      e.t_s = t;
      e.s_m = f.s_m;
      e.x << f.n_m, f.mu_rad, est.vx_mps, est.vy_mps, est.r_radps, 0.0, est.delta_rad;
      // F_M is the planner's virtual input: continue it from the previous plan
      e.x(X::kFm) = plan ? plan->x[1](X::kFm) * (1.0 / mpc_settings.time_scaling) +
                               plan->x[0](X::kFm) * (1.0 - 1.0 / mpc_settings.time_scaling)
                         : 0.0;
      plan = &mpc.step(e);
      mpc_times.push_back(plan->solve_time_s);
      if (!plan->ok) ++sum.mpc_failures;
      // A take-over lasts hold_s; then the MPC gets the car back (off the line, maybe off the
      // track) unless it is still failing.
      const bool failing = plan->consecutive_failures >= emergency.settings().failed_ticks;
      const bool unsafe = failing || (!in_emergency && laps.excess() == 0.0 &&
                                      predictedExcess(p, *plan, *race.track, 12) > emergency.settings().predicted_excess_m);
      if (unsafe) {
        if (!in_emergency) ++sum.emergency_activations;
        in_emergency = true;
        emergency_until = t + emergency.settings().hold_s;
        llc->setTrajectory(emergency.plan(t, *race.track, f.s_m, f.n_m, f.mu_rad, est.vx_mps));
      } else if (in_emergency && t < emergency_until) {
        llc->setTrajectory(emergency.plan(t, *race.track, f.s_m, f.n_m, f.mu_rad, est.vx_mps));
      } else {
        in_emergency = false;
        llc->setTrajectory(planning::MpcCurv::targets(p, mpc_settings, *plan));
      }
      if (opt.progress && step % (per_mpc * 40) == 0)
        opt.progress(std::min(1.0, (laps.laps().size() + laps.s() / race.track->length()) / opt.laps));
    }
    if (in_emergency) sum.emergency_time_s += dt;
    if (step % per_llc == 0) {
      const auto tl = Clock::now();
      request = llc->step(t, est);
      llc_times.push_back(std::chrono::duration<double>(Clock::now() - tl).count());
      const control::LlcDiagnostics& d = llc->diagnostics();
      if (est.vx_mps > 3.0 && !d.fallback) {
        const double e = d.targets.r_radps - car.state().r_radps;
        yaw_err2 += e * e;
        yaw_ref2 += d.targets.r_radps * d.targets.r_radps;
        ++yaw_samples;
      }
    }
    // motor controllers at 1 kHz with traction control on the measured wheel speeds
    const WheelArray ground = control::wheelGroundSpeeds(est.vx_mps, est.vy_mps, est.r_radps, est.delta_rad, nominal.geometry());
    command = request;
    command.torque_nm = motors.step(request.torque_nm, est.omega_radps, ground, dt);
    car.step(command, dt);
    const VehicleState truth = car.truth();
    estimator.record(truth);
    t = (step + 1) * dt;
    if (!std::isfinite(truth.x_m) || !std::isfinite(truth.vx_mps)) {
      sum.failure = "plant state became non-finite";
      break;
    }
    const CarOutputs& out = car.outputs();
    if (truth.vx_mps > 3.0) {
      sum.max_ax_mps2 = std::max(sum.max_ax_mps2, out.ax_mps2);
      sum.min_ax_mps2 = std::min(sum.min_ax_mps2, out.ax_mps2);
      sum.max_ay_mps2 = std::max(sum.max_ay_mps2, std::abs(out.ay_mps2));
      for (int w = 0; w < 4; ++w) {
        sum.max_slip_ratio_1 = std::max(sum.max_slip_ratio_1, std::abs(out.slip_ratio_1[w]));
        ++slip_samples;
        if (out.slip_ratio_1[w] <= slip_hi + 0.02 && out.slip_ratio_1[w] >= slip_lo - 0.02) ++slip_inside;
      }
    }
    laps.update(t, truth.x_m, truth.y_m, truth.psi_rad);
    if (opt.keep_log && (step + 1) % per_llc == 0) {
      const control::LlcDiagnostics& d = llc->diagnostics();
      LogRow r{};
      r.t_s = t;
      r.x_m = truth.x_m;
      r.y_m = truth.y_m;
      r.psi_rad = truth.psi_rad;
      r.vx_mps = truth.vx_mps;
      r.vy_mps = truth.vy_mps;
      r.r_radps = truth.r_radps;
      r.ax_mps2 = out.ax_mps2;
      r.ay_mps2 = out.ay_mps2;
      r.s_m = laps.s();
      r.n_m = laps.n();
      r.mu_rad = laps.mu();
      r.excess_m = laps.excess();
      r.target_ax_mps2 = d.targets.ax_mps2;
      r.target_r_radps = d.targets.r_radps;
      r.target_delta_rad = d.targets.delta_rad;
      r.delta_rad = truth.delta_rad;
      r.delta_cmd_rad = command.steering_rad;
      r.torque_fl_nm = command.torque_nm[kFL];
      r.torque_fr_nm = command.torque_nm[kFR];
      r.torque_rl_nm = command.torque_nm[kRL];
      r.torque_rr_nm = command.torque_nm[kRR];
      r.yaw_moment_nm = d.yaw_moment_nm;
      r.mtv_plan_nm = d.targets.mtv_nm;
      r.fm_plan_n = d.targets.fm_n;
      r.slip_fl_1 = out.slip_ratio_1[kFL];
      r.slip_fr_1 = out.slip_ratio_1[kFR];
      r.slip_rl_1 = out.slip_ratio_1[kRL];
      r.slip_rr_1 = out.slip_ratio_1[kRR];
      r.lap = static_cast<int>(laps.laps().size()) + 1;
      r.emergency = in_emergency;
      sum.log.push_back(r);
    }
    if (sum.stopAfterStep(laps, opt.laps, opt.abort_excess_m, t, t_max)) break;
  }
  sum.llc = TimingStats::of(llc_times);
  sum.yaw_rate_rms_error_radps = yaw_samples ? std::sqrt(yaw_err2 / yaw_samples) : 0.0;
  sum.yaw_rate_rms_relative_1 = yaw_ref2 > 0.0 ? std::sqrt(yaw_err2 / yaw_ref2) : 0.0;
  sum.slip_band_fraction_1 = slip_samples ? static_cast<double>(slip_inside) / slip_samples : 1.0;
  sum.close(laps, std::move(mpc_times), t, std::chrono::duration<double>(Clock::now() - wall0).count());
  return sum;
}

}  // namespace codrive::sim
