#include "sim/closed_loop/observers/log_observer.hpp"

namespace codrive::sim {

LogObserver::LogObserver(const LoopLinks& links, const LapMonitor& laps, int every_ticks, std::vector<LogRow>& rows)
    : links_(links), laps_(laps), every_(every_ticks), rows_(rows) {}

bool LogObserver::observe(double t_s) {
  if (++calls_ % every_ != 0) return false;
  const PlantReport* plant = links_.truth.lastSent();
  const LlcReport* llc = links_.llc_report.lastSent();
  const TorqueMessage* torque = links_.torque_bus.lastSent();
  const TargetsMessage* targets = links_.targets.lastSent();
  if (!plant || !llc || !torque) return false;
  const VehicleState& truth = plant->truth;
  const CarOutputs& out = plant->outputs;
  const control::LlcDiagnostics& d = llc->diagnostics;
  LogRow r{};
  r.t_s = t_s;
  r.x_m = truth.x_m;
  r.y_m = truth.y_m;
  r.psi_rad = truth.psi_rad;
  r.vx_mps = truth.vx_mps;
  r.vy_mps = truth.vy_mps;
  r.r_radps = truth.r_radps;
  r.ax_mps2 = out.ax_mps2;
  r.ay_mps2 = out.ay_mps2;
  r.s_m = laps_.s();
  r.n_m = laps_.n();
  r.mu_rad = laps_.mu();
  r.excess_m = laps_.excess();
  r.target_ax_mps2 = d.targets.ax_mps2;
  r.target_r_radps = d.targets.r_radps;
  r.target_delta_rad = d.targets.delta_rad;
  r.delta_rad = truth.delta_rad;
  r.delta_cmd_rad = llc->command.steering_rad;
  r.torque_fl_nm = torque->torque_nm[kFL];
  r.torque_fr_nm = torque->torque_nm[kFR];
  r.torque_rl_nm = torque->torque_nm[kRL];
  r.torque_rr_nm = torque->torque_nm[kRR];
  r.yaw_moment_nm = d.yaw_moment_nm;
  r.mtv_plan_nm = d.targets.mtv_nm;
  r.delay_shift_s = d.delay_shift_s;
  const PlanMessage* plan = links_.plan.lastSent();
  r.grip_factor_1 = plan ? plan->grip_factor_1 : 1.0;
  r.lateral_grip_factor_1 = plan ? plan->lateral_grip_factor_1 : 1.0;
  r.fm_plan_n = d.targets.fm_n;
  r.slip_fl_1 = out.slip_ratio_1[kFL];
  r.slip_fr_1 = out.slip_ratio_1[kFR];
  r.slip_rl_1 = out.slip_ratio_1[kRL];
  r.slip_rr_1 = out.slip_ratio_1[kRR];
  r.lap = static_cast<int>(laps_.laps().size()) + 1;
  r.emergency = targets && targets->emergency;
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
