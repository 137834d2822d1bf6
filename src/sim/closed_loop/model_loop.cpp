#include "sim/closed_loop/model_loop.hpp"

#include <chrono>
#include <cmath>

#include "model/rk4.hpp"
#include "planning/mpc_curv.hpp"

namespace codrive::sim {

namespace X = model::X;
namespace U = model::U;

namespace {

/// Planar bicycle-model state: the reduced model state read as (Y, psi, vx, vy, r, F_M, delta)
/// plus X.
struct PlanarState {
  double x_m = 0.0;
  model::State q = model::State::Zero();  // q(kN) = y, q(kMu) = psi
};

PlanarState derivative(const model::VehicleParams& p, const model::LowSpeedBlend& blend, const PlanarState& s,
                       const model::Input& u) {
  PlanarState d;
  d.q = model::timeDerivative<double>(p, s.q, u, 0.0, blend);
  d.x_m = model::progressRate<double>(s.q, 0.0);
  return d;
}

PlanarState rk4(const model::VehicleParams& p, const model::LowSpeedBlend& blend, const PlanarState& s,
                const model::Input& u, double h) {
  // [q; X] as one vector for the shared step
  using Planar = Eigen::Matrix<double, model::kNx + 1, 1>;
  const auto rate = [&](const Planar& y) {
    const PlanarState d = derivative(p, blend, {y(model::kNx), y.head<model::kNx>()}, u);
    Planar r;
    r << d.q, d.x_m;
    return r;
  };
  Planar y;
  y << s.q, s.x_m;
  y = model::rk4(rate, y, h);
  return {y(model::kNx), y.head<model::kNx>()};
}

}  // namespace

RunSummary runOnModel(const RaceSetup& race, const LoopOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  const model::VehicleParams& p = race.vehicle;
  planning::MpcSettings mpc_settings = race.mpc;
  mpc_settings.torque_vectoring = race.stack.torque_vectoring;
  planning::MpcCurv mpc(p, mpc_settings, race.line, race.track);

  RunSummary sum;
  sum.stack = race.stack.name;
  sum.track = race.track_name;
  sum.map = race.track->mapReport();
  sum.plant = "model";
  sum.delays.mpc_mode = "none";  // the idealised check: MPC inputs act at once
  sum.tro_lap_time_s = race.tro.lap_time_s;

  // standing start on the start/finish line, on the centre line, along the track
  PlanarState s;
  const Eigen::Vector2d p0 = race.track->position(0.0);
  s.x_m = p0.x();
  s.q(X::kN) = p0.y();
  s.q(X::kMu) = race.track->heading(0.0);

  LapMonitor laps(*race.track, race.track_margin_m, p.corner_length_m, p.corner_width_m);
  const double dt_plant = 1e-3;
  const int plant_per_mpc = static_cast<int>(std::lround(1.0 / (mpc_settings.rate_hz * dt_plant)));
  const double t_max = 60.0 + 4.0 * opt.laps * std::max(race.tro.lap_time_s, 5.0);
  std::vector<double> mpc_times;
  long qp_iterations = 0;
  model::Input u = model::Input::Zero();
  double s_track = 0.0;
  double t = 0.0;
  laps.update(t, s.x_m, s.q(X::kN), s.q(X::kMu));
  const planning::MpcPlan* plan = nullptr;
  for (long step = 0;; ++step) {
    t = step * dt_plant;
    if (step % plant_per_mpc == 0) {
      const track::FrenetPose f = race.track->project(s.x_m, s.q(X::kN), s.q(X::kMu), s_track);
      s_track = f.s_m;
      planning::MpcEstimate e;
      e.t_s = t;
      e.s_m = f.s_m;
      e.x = s.q;
      e.x(X::kN) = f.n_m;
      e.x(X::kMu) = f.mu_rad;
      plan = &mpc.step(e);
      mpc_times.push_back(plan->solve_time_s);
      sum.mpc_steps.push_back({t, plan->solve_time_s, plan->ok});
      if (!plan->ok) ++sum.mpc_failures;
      sum.countMpcOutcome(plan->outcome);
      qp_iterations += plan->qp_iterations;
      sum.mpc_qp_iterations_max = std::max(sum.mpc_qp_iterations_max, plan->qp_iterations);
      u = plan->u.front();
      if (opt.progress && step % (plant_per_mpc * 40) == 0)
        opt.progress(std::min(1.0, (laps.laps().size() + laps.s() / race.track->length()) / opt.laps));
    }
    const PlanarState next = rk4(p, mpc_settings.low_speed, s, u, dt_plant);
    const PlanarState d = derivative(p, mpc_settings.low_speed, s, u);
    s = next;
    s.q(X::kFm) = std::clamp(s.q(X::kFm), p.fm_min_n, p.fm_max_n);
    s.q(X::kDelta) = std::clamp(s.q(X::kDelta), -p.delta_max_rad, p.delta_max_rad);
    t = (step + 1) * dt_plant;
    if (!s.q.allFinite() || !std::isfinite(s.x_m)) {
      sum.failure = "plant state became non-finite";
      break;
    }
    const double ax = d.q(X::kVx) - s.q(X::kR) * s.q(X::kVy);
    const double ay = d.q(X::kVy) + s.q(X::kR) * s.q(X::kVx);
    if (s.q(X::kVx) > 3.0) {
      sum.max_ax_mps2 = std::max(sum.max_ax_mps2, ax);
      sum.min_ax_mps2 = std::min(sum.min_ax_mps2, ax);
      sum.max_ay_mps2 = std::max(sum.max_ay_mps2, std::abs(ay));
    }
    laps.update(t, s.x_m, s.q(X::kN), s.q(X::kMu));
    if (opt.keep_log && (step + 1) % 5 == 0) {
      // no estimator and no delays here: what the computer has is the truth itself, so the
      // estimate's columns, its stamp and its track position are the true_ ones
      LogRow r{};
      LogTruth& q = r.truth;
      q.x_m = s.x_m;
      q.y_m = s.q(X::kN);
      q.psi_rad = s.q(X::kMu);
      q.vx_mps = s.q(X::kVx);
      q.vy_mps = s.q(X::kVy);
      q.r_radps = s.q(X::kR);
      q.ax_mps2 = ax;
      q.ay_mps2 = ay;
      q.delta_rad = s.q(X::kDelta);
      q.s_m = laps.s();
      q.n_m = laps.n();
      q.mu_rad = laps.mu();
      q.excess_m = laps.excess();
      r.t_s = r.t_est_s = t;
      r.x_m = q.x_m;
      r.y_m = q.y_m;
      r.psi_rad = q.psi_rad;
      r.vx_mps = q.vx_mps;
      r.vy_mps = q.vy_mps;
      r.r_radps = q.r_radps;
      r.ax_mps2 = q.ax_mps2;
      r.ay_mps2 = q.ay_mps2;
      r.delta_rad = q.delta_rad;
      r.s_m = q.s_m;
      r.n_m = q.n_m;
      r.mu_rad = q.mu_rad;
      r.delta_cmd_rad = r.target_delta_rad = s.q(X::kDelta);
      r.target_r_radps = plan ? plan->x.front()(X::kR) : 0.0;
      r.mtv_plan_nm = r.yaw_moment_nm = u(U::kMtv);
      r.grip_factor_1 = 1.0;
      r.lateral_grip_factor_1 = 1.0;
      r.fm_plan_n = s.q(X::kFm);
      r.lap = static_cast<int>(laps.laps().size()) + 1;
      sum.log.push_back(r);
    }
    if (sum.stopAfterStep(laps, opt.laps, opt.abort_excess_m, t, t_max)) break;
  }
  sum.mpc_qp_iterations_mean = mpc_times.empty() ? 0.0 : static_cast<double>(qp_iterations) / mpc_times.size();
  sum.close(laps, std::move(mpc_times), t, std::chrono::duration<double>(Clock::now() - wall0).count());
  return sum;
}

}  // namespace codrive::sim
