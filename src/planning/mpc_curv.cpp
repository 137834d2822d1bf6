#include "planning/mpc_curv.hpp"

#include <algorithm>
#include <cmath>

#include "planning/tro.hpp"

namespace codrive::planning {

namespace X = model::X;
namespace U = model::U;
using model::kNu;
using model::kNx;

std::string statusText(const MpcPlan& plan) {
  return std::string(solver::toString(plan.outcome)) + "/" + solver::toString(plan.qp_status);
}

std::string violationName(const MpcPlan& plan) {
  if (plan.violation_stage < 0) return "";
  const int row = plan.violation_row;
  if (row >= 0) return model::constraintName(row);
  const int i = -2 - row;
  return std::string("bound ") + (i < kNx ? model::stateName(i) : model::inputName(i - kNx));
}

MpcCurv::MpcCurv(const model::VehicleParams& vehicle, const MpcSettings& settings, const Raceline& line,
                 std::shared_ptr<const track::ReferencePath> track)
    : vehicle_(vehicle),
      settings_(settings),
      track_(std::move(track)),
      line_(line),
      problem_(vehicle_, settings_),
      sqp_(problem_, settings_.sqp),
      z_(settings.horizon, Eigen::VectorXd::Zero(model::kNz)),
      z_prev_(z_),
      xt_(Eigen::VectorXd::Zero(kNx)),
      xt_prev_(xt_),
      s_pred_(settings.horizon + 1, 0.0) {
  std::vector<double> v, n;
  for (int k = 0; k < line.size(); ++k) {
    v.push_back(std::min(line.x[k](X::kVx), settings.vmax_mps));
    n.push_back(line.x[k](X::kN));
  }
  rho_long_nominal_1_ = vehicle_.ellipse_rho_long;
  lambda_nominal_1_ = vehicle_.ellipse_lambda;
  v_ref_ = PeriodicProfile(line.s_m, std::move(v), track_->length());
  n_ref_ = PeriodicProfile(line.s_m, std::move(n), track_->length());
}

void MpcCurv::setGripFactors(double braking_1, double lateral_1) {
  auto atLeastOne = [](double f) { return std::isfinite(f) ? std::max(f, 1.0) : 1.0; };
  vehicle_.ellipse_rho_long = rho_long_nominal_1_ * atLeastOne(braking_1);
  vehicle_.ellipse_lambda = lambda_nominal_1_ / atLeastOne(lateral_1);
  problem_.setGrip(vehicle_.ellipse_lambda, vehicle_.ellipse_rho_long);
}

double MpcCurv::terminalSpeed_mps(double v_line_mps) const {
  // The line was optimised with the nominal grip; with a share q of it, a corner taken at the
  // limit, kappa v^2 = lambda D (g + c v^2) with c = C_l / m, is taken at
  // v'^2 = q g v^2 / (g + (1 - q) c v^2). Where the line is not at the limit this is slower than
  // needed: only while the observer finds the car short of grip.
  const double q = (vehicle_.ellipse_lambda / lambda_nominal_1_) * (rho_long_nominal_1_ / vehicle_.ellipse_rho_long);
  if (q >= 1.0) return v_line_mps;
  const double g = model::VehicleParams::kGravity_mps2, c = vehicle_.lift_coeff_ns2pm2 / vehicle_.mass_kg;
  const double v2 = v_line_mps * v_line_mps;
  return std::sqrt(q * g * v2 / (g + (1.0 - q) * c * v2));
}

void MpcCurv::reset() {
  have_solution_ = false;
  rolling_ = false;
}

void MpcCurv::initialiseFromLine(const MpcEstimate& e) {
  // Along the racing line from the current progress, at the line's speed but never faster than
  // the car can reach from where it is (a standing start ramps up).
  const int n = settings_.horizon;
  const double dt = settings_.stageTime_s();
  const double a_ramp = 8.0;  // [m/s^2] plausible launch acceleration for the guess
  double s = e.s_m;
  auto lineIndex = [&](double sq) {
    const double w = track_->wrap(sq);
    const auto it = std::upper_bound(line_.s_m.begin(), line_.s_m.end(), w);
    return std::max(0, static_cast<int>(it - line_.s_m.begin()) - 1);
  };
  for (int k = 0; k <= n; ++k) {
    const int i = lineIndex(s);
    model::State x = line_.x[i];
    const double v_line = std::max(line_.x[i](X::kVx), 1.0);
    const double v = std::min(v_line, std::max(e.x(X::kVx), 0.0) + a_ramp * k * dt);
    const double ratio = v / v_line;
    x(X::kVx) = v;
    x(X::kVy) *= ratio;
    x(X::kR) *= ratio;
    // while the ramp holds the speed below the line's, the guess drives with the force of the
    // ramp (the line's own force may be braking for a corner the car reaches much slower)
    if (v < v_line) x(X::kFm) = model::straightLineMotorForce(vehicle_, a_ramp, v);
    model::Input u = k < n ? line_.u[i] : model::Input::Zero();
    if (!settings_.torque_vectoring) u(U::kMtv) = 0.0;
    if (k == 0) x = e.x;
    if (k < n) z_[k] = MpcProblem::scaleStage(x, u);
    else xt_ = MpcProblem::scaleState(x);
    s += std::max(model::progressRate(x, track_->curvature(s)), 0.5) * dt;
  }
}

void MpcCurv::shiftWarmStart(double dt_shift_s, const MpcEstimate& e) {
  // New stage k sits at fractional index k + dt_shift / dt of the previous solution. Fixed-size
  // vectors: the interpolation takes no heap.
  const int n = settings_.horizon;
  const double f = std::max(0.0, dt_shift_s / settings_.stageTime_s());
  sqp_.shiftDuals(f);  // the multipliers follow the trajectory
  using StateVector = Eigen::Matrix<double, kNx, 1>;
  using InputVector = Eigen::Matrix<double, kNu, 1>;
  auto prevState = [&](int k) -> StateVector { return k < n ? StateVector(z_prev_[k].head<kNx>()) : StateVector(xt_prev_); };
  for (int k = 0; k <= n; ++k) {
    const double q = k + f;
    const int i = std::min(static_cast<int>(std::floor(q)), n);
    const double w = std::min(q - i, 1.0);
    StateVector x;
    if (i >= n) {
      x = xt_prev_;
    } else {
      x = (1.0 - w) * prevState(i) + w * prevState(i + 1);
    }
    if (k < n) {
      InputVector u;
      if (i >= n - 1) {
        u = z_prev_[n - 1].tail<kNu>();
        u(U::kDFm) = u(U::kDDelta) = 0.0;  // hold the lifted states at the end
      } else {
        u = (1.0 - w) * z_prev_[i].tail<kNu>() + w * z_prev_[i + 1].tail<kNu>();
      }
      z_[k].head<kNx>() = x;
      z_[k].tail<kNu>() = u;
    } else {
      xt_ = x;
    }
  }
  z_[0].head<kNx>() = MpcProblem::scaleState(e.x);
}

void MpcCurv::setPathData(const MpcEstimate& e) {
  const int n = settings_.horizon;
  const double dt = settings_.stageTime_s();
  s_pred_[0] = e.s_m;
  for (int k = 0; k < n; ++k) {
    const double s = s_pred_[k];
    const model::PathPoint pp{track_->curvature(s), track_->widthLeft(s), track_->widthRight(s), n_ref_.at(s)};
    problem_.setPath(k, pp);
    const model::State x = MpcProblem::stateOf(z_[k]);
    // the warm start's speed: the stage's linearisation point
    problem_.setSubsteps(k, x(X::kVx) < settings_.rk2_substeps_below_mps ? settings_.rk2_substeps : 1);
    const double sdot = std::clamp(model::progressRate(x, pp.kappa_radpm), 0.0, 100.0);
    s_pred_[k + 1] = s + sdot * dt;
  }
  const double s_end = s_pred_[n];
  problem_.setTerminalSpeed(terminalSpeed_mps(v_ref_.at(s_end)));
  problem_.setTerminalWidths(track_->widthLeft(s_end), track_->widthRight(s_end));
  problem_.setTerminalOffset(n_ref_.at(s_end));
}

void MpcCurv::writePlan(double t_s) {
  const int n = settings_.horizon;
  plan_.t0_s = t_s;
  plan_.dt_s = settings_.stageTime_s();
  plan_.s_m = s_pred_;
  plan_.x.resize(n + 1);
  plan_.u.resize(n);
  for (int k = 0; k < n; ++k) {
    plan_.x[k] = MpcProblem::stateOf(z_[k]);
    plan_.u[k] = MpcProblem::inputOf(z_[k]);
  }
  plan_.x[n] = xt_.cwiseProduct(stateScale());
}

const MpcPlan& MpcCurv::step(const MpcEstimate& measured) {
  MpcEstimate e = measured;
  e.x = model::lowSpeedConsistentState(vehicle_, measured.x, settings_.low_speed);
  // Below the dynamic model's speed the previous plan is a poor linearisation point (slip angles
  // over a small v_x are far from linear, and a plan that keeps the car at rest is a local
  // minimum warm starting never leaves): start each tick from the line, which ramps the speed up.
  // Hysteresis: once rolling above the dynamic speed, only a car slowed to the kinematic speed
  // counts as slow again, so noise and latency around one threshold cannot make the ticks
  // alternate between a launch from the line and a warm-started plan.
  const double slow_below_mps = rolling_ ? settings_.low_speed.v_kinematic_mps : settings_.low_speed.v_dynamic_mps;
  const bool slow = e.x(X::kVx) < slow_below_mps;
  rolling_ = e.x(X::kVx) >= (slow ? settings_.low_speed.v_dynamic_mps : slow_below_mps);
  const bool failing = plan_.consecutive_failures >= settings_.reinit_after_failures;
  const bool fresh = !have_solution_ || slow || failing;
  plan_.reinitialised = fresh;
  if (fresh) {
    initialiseFromLine(e);
    sqp_.resetDuals();
    if (failing) plan_.consecutive_failures = 0;  // a slow start keeps counting failures
  } else {
    shiftWarmStart(e.t_s - t_prev_, e);
  }
  const bool below_dynamic = e.x(X::kVx) < settings_.low_speed.v_dynamic_mps;
  sqp_.settings().max_iterations = below_dynamic ? settings_.sqp_iterations_low_speed : settings_.sqp.max_iterations;
  problem_.setInitialState(e.x);
  // the progress grid comes from the warm start; one refinement after the shift
  setPathData(e);
  z_prev_ = z_;  // the shifted plan is the fallback
  xt_prev_ = xt_;

  const solver::SqpStatus status = sqp_.solve(problem_, z_, xt_);
  const solver::SqpStats& st = sqp_.stats();
  plan_.outcome = status;
  plan_.qp_status = st.qp_status;
  plan_.solve_time_s = st.solve_time_s;
  plan_.sqp_iterations = st.iterations;
  plan_.qp_iterations = st.qp_iterations;
  plan_.max_violation = st.max_violation;
  plan_.violation_stage = st.violated_stage;
  plan_.violation_row = st.violated_row;

  bool finite = true;
  for (const auto& zk : z_) finite = finite && zk.allFinite();
  finite = finite && xt_.allFinite();
  plan_.ok = finite && solver::succeeded(status);
  plan_.fallback = !plan_.ok;
  if (plan_.ok) {
    plan_.consecutive_failures = 0;
  } else {
    ++plan_.consecutive_failures;
    z_ = z_prev_;
    xt_ = xt_prev_;
  }
  // progress along the new solution, for the outputs and the next tick's path data
  const double dt = settings_.stageTime_s();
  for (int k = 0; k < settings_.horizon; ++k) {
    const model::State x = MpcProblem::stateOf(z_[k]);
    s_pred_[k + 1] = s_pred_[k] + std::clamp(model::progressRate(x, problem_.path(k).kappa_radpm), 0.0, 100.0) * dt;
  }
  writePlan(e.t_s);
  z_prev_ = z_;
  xt_prev_ = xt_;
  t_prev_ = e.t_s;
  have_solution_ = true;
  return plan_;
}

void MpcCurv::targets(const model::VehicleParams& vehicle, const MpcSettings& settings, const MpcPlan& plan,
                      TargetTrajectory& t) {
  const int n = static_cast<int>(plan.u.size());
  for (std::vector<double>* v : {&t.t_s, &t.ax_mps2, &t.vx_mps, &t.r_radps, &t.delta_rad, &t.ddelta_radps, &t.fm_n,
                                 &t.mtv_nm})
    v->resize(n + 1);
  for (int k = 0; k <= n; ++k) {
    const model::State& x = plan.x[k];
    const model::Input u = k < n ? plan.u[k] : plan.u[n - 1];
    const model::State dx = model::timeDerivative<double>(vehicle, x, u, 0.0, settings.low_speed);
    t.t_s[k] = plan.t0_s + k * plan.dt_s;
    // accelerometer reading in the body frame: v_x_dot - r v_y
    t.ax_mps2[k] = dx(X::kVx) - x(X::kR) * x(X::kVy);
    t.vx_mps[k] = x(X::kVx);
    t.r_radps[k] = x(X::kR);
    t.delta_rad[k] = x(X::kDelta);
    t.ddelta_radps[k] = u(U::kDDelta);
    t.fm_n[k] = x(X::kFm);
    t.mtv_nm[k] = u(U::kMtv);
  }
}

TargetTrajectory MpcCurv::targets(const model::VehicleParams& vehicle, const MpcSettings& settings, const MpcPlan& plan) {
  TargetTrajectory t;
  targets(vehicle, settings, plan, t);
  return t;
}

}  // namespace codrive::planning
