#include "loop/observers/log_observer.hpp"

#include <limits>

#include "sim/car/brake_blend.hpp"

namespace codrive::sim {

LogObserver::LogObserver(const LoopLinks& links, const LapMonitor& laps, const track::ReferencePath& track,
                         int every_ticks, std::vector<LogRow>& rows)
    : links_(links), laps_(laps), track_(track), every_(every_ticks), rows_(rows) {}

namespace {

/// The targets the LLC tracked and what it commanded; without an LLC (the model plant) the plan's
/// first stage is the target and its input acts as it is.
void addTargets(LogRow& r, const LlcReport* llc, const PlanMessage* plan, const PlantReport& plant) {
  if (llc) {
    const control::LlcDiagnostics& d = llc->diagnostics;
    r.target_ax_mps2 = d.targets.ax_mps2;
    r.target_r_radps = d.targets.r_radps;
    r.target_delta_rad = d.targets.delta_rad;
    r.delta_cmd_rad = llc->command.steering_rad;
    r.yaw_moment_nm = d.yaw_moment_nm;
    r.mtv_plan_nm = d.targets.mtv_nm;
    r.delay_shift_s = d.delay_shift_s;
    r.fm_plan_n = d.targets.fm_n;
  } else if (plan && !plan->targets.empty()) {
    const TargetTrajectory& t = plan->targets;
    r.target_ax_mps2 = t.ax_mps2.front();
    r.target_r_radps = t.r_radps.front();
    r.target_delta_rad = t.delta_rad.front();
    r.delta_cmd_rad = plant.truth.delta_rad;
    r.yaw_moment_nm = r.mtv_plan_nm = plan->first_input(model::U::kMtv);
    r.fm_plan_n = t.fm_n.front();
  }
}

}  // namespace

bool LogObserver::observe(double t_s) {
  if (++calls_ % every_ != 0) return false;
  const PlantReport* plant = links_.truth.lastSent();
  const VehicleState* est = links_.estimate.lastSent();
  const LlcReport* llc = links_.llc_report.lastSent();
  const TorqueMessage* torque = links_.torque_bus.lastSent();
  const TargetsMessage* targets = links_.targets.lastSent();
  const MotorReport* motors = links_.motor_report.lastSent();
  if (!plant || !est) return false;
  const PlanMessage* plan = links_.plan.lastSent();
  LogRow r{};
  // what the car's computer has
  r.t_s = t_s;
  r.t_est_s = est->t_s;
  r.x_m = est->x_m;
  r.y_m = est->y_m;
  r.psi_rad = est->psi_rad;
  r.vx_mps = est->vx_mps;
  r.vy_mps = est->vy_mps;
  r.r_radps = est->r_radps;
  r.ax_mps2 = est->ax_mps2;
  r.ay_mps2 = est->ay_mps2;
  r.delta_rad = est->delta_rad;
  if (finiteEstimate(*est)) {
    const track::FrenetPose f = track_.project(est->x_m, est->y_m, est->psi_rad, s_est_m_);
    s_est_m_ = f.s_m;
    r.s_m = f.s_m;
    r.n_m = f.n_m;
    r.mu_rad = f.mu_rad;
  } else {  // a non-finite estimate has no place on the track (and must not spoil the warm start)
    r.s_m = r.n_m = r.mu_rad = std::numeric_limits<double>::quiet_NaN();
  }
  addTargets(r, llc, plan, *plant);
  if (torque) {
    r.torque_fl_nm = torque->torque_nm[kFL];
    r.torque_fr_nm = torque->torque_nm[kFR];
    r.torque_rl_nm = torque->torque_nm[kRL];
    r.torque_rr_nm = torque->torque_nm[kRR];
  }
  r.grip_factor_1 = plan ? plan->grip_factor_1 : 1.0;
  r.lateral_grip_factor_1 = plan ? plan->lateral_grip_factor_1 : 1.0;
  const WheelArray slip = motors ? motors->slip_ratio_1 : WheelArray{};
  r.slip_fl_1 = slip[kFL];
  r.slip_fr_1 = slip[kFR];
  r.slip_rl_1 = slip[kRL];
  r.slip_rr_1 = slip[kRR];
  r.lap = static_cast<int>(laps_.laps().size()) + 1;
  r.emergency = targets && targets->emergency;
  // the plant's truth
  const VehicleState& truth = plant->truth;
  LogTruth& q = r.truth;
  q.setState(truth);  // its IMU accelerations are the plant's outputs
  q.s_m = laps_.s();
  q.n_m = laps_.n();
  q.mu_rad = laps_.mu();
  q.excess_m = laps_.excess();
  q.torque_nm = wheelTorque_nm(plant->motor_torque_nm, plant->brake_torque_nm, truth.omega_radps);
  q.slip_ratio_1 = plant->outputs.slip_ratio_1;
  rows_.push_back(r);
  return false;
}

bool ProgressObserver::observe(double t_s) {
  if (progress_ && t_s >= next_s_) {
    progress_(fraction_());
    next_s_ = t_s + 1.0;
  }
  return false;
}

}  // namespace codrive::sim
