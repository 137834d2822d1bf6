#include "loop/observers/metrics_observer.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {

MetricsObserver::MetricsObserver(const LoopLinks& links, double slip_min_1, double slip_max_1, double base_period_s)
    : links_(links), slip_lo_(slip_min_1), slip_hi_(slip_max_1), dt_s_(base_period_s) {
  mpc_times_s_.reserve(1 << 16);
  mpc_steps_.reserve(1 << 16);
  llc_times_s_.reserve(1 << 18);
}

bool MetricsObserver::observe(double) {
  if (links_.plan.sentCount() != plans_) {
    plans_ = links_.plan.sentCount();
    const PlanMessage& p = *links_.plan.lastSent();
    mpc_times_s_.push_back(p.solve_time_s);
    mpc_steps_.push_back({p.t_s, p.solve_time_s, p.ok});
    if (!p.ok) ++mpc_failures_;
    ++mpc_outcomes_[static_cast<std::size_t>(p.outcome)];
    qp_iterations_ += p.qp_iterations;
    qp_iterations_max_ = std::max(qp_iterations_max_, p.qp_iterations);
  }
  if (links_.targets.sentCount() != targets_) {
    targets_ = links_.targets.sentCount();
    const TargetsMessage& t = *links_.targets.lastSent();
    const bool emergency = t.emergency;
    if (emergency && !in_emergency_) {
      ++emergency_activations_;
      if (first_cause_ == TakeOver::kNone) first_cause_ = t.cause;
    }
    in_emergency_ = emergency;
  }
  if (in_emergency_) emergency_time_s_ += dt_s_;
  const PlantReport* plant = links_.truth.lastSent();
  if (!plant) return false;
  if (links_.llc_report.sentCount() != llc_ticks_) {
    llc_ticks_ = links_.llc_report.sentCount();
    const LlcReport& l = *links_.llc_report.lastSent();
    llc_times_s_.push_back(l.compute_time_s);
    if (l.estimate_vx_mps > 3.0 && !l.diagnostics.fallback) {
      const double e = l.diagnostics.targets.r_radps - plant->truth.r_radps;
      yaw_err2_ += e * e;
      yaw_ref2_ += l.diagnostics.targets.r_radps * l.diagnostics.targets.r_radps;
      ++yaw_samples_;
    }
  }
  if (links_.truth.sentCount() != plant_reports_) {
    // the torques acted over the step that ended at this report
    plant_reports_ = links_.truth.sentCount();
    const double dt_s = plant->t_s - last_plant_s_;
    last_plant_s_ = plant->t_s;
    double regen_w = 0.0, drive_w = 0.0, friction_w = 0.0;
    for (int w = 0; w < 4; ++w) {
      const double p_w = plant->motor_torque_nm[w] * plant->truth.omega_radps[w];
      (p_w < 0.0 ? regen_w : drive_w) += std::abs(p_w);
      friction_w += plant->brake_torque_nm[w] * std::abs(plant->truth.omega_radps[w]);
    }
    braking_.regen_j += regen_w * dt_s;
    braking_.friction_j += friction_w * dt_s;
    braking_.peak_charge_power_w = std::max(braking_.peak_charge_power_w, regen_w - drive_w);
  }
  final_speed_mps_ = std::hypot(plant->truth.vx_mps, plant->truth.vy_mps);
  const CarOutputs& out = plant->outputs;
  if (plant->truth.vx_mps > 3.0) {
    max_ax_ = std::max(max_ax_, out.ax_mps2);
    min_ax_ = std::min(min_ax_, out.ax_mps2);
    max_ay_ = std::max(max_ay_, std::abs(out.ay_mps2));
    for (int w = 0; w < 4; ++w) {
      max_slip_ = std::max(max_slip_, std::abs(out.slip_ratio_1[w]));
      ++slip_samples_;
      if (out.slip_ratio_1[w] <= slip_hi_ + 0.02 && out.slip_ratio_1[w] >= slip_lo_ - 0.02) ++slip_inside_;
    }
  }
  return false;
}

void MetricsObserver::writeTo(RunSummary& s) const {
  s.mpc_failures = mpc_failures_;
  s.mpc_outcomes = mpc_outcomes_;
  s.mpc_qp_iterations_mean = mpc_times_s_.empty() ? 0.0 : static_cast<double>(qp_iterations_) / mpc_times_s_.size();
  s.mpc_qp_iterations_max = qp_iterations_max_;
  s.mpc_steps = mpc_steps_;
  s.emergency_activations = emergency_activations_;
  s.emergency_time_s = emergency_time_s_;
  s.emergency_cause = toString(first_cause_);
  s.final_speed_mps = final_speed_mps_;
  s.braking = braking_;
  s.llc = TimingStats::of(llc_times_s_);
  s.max_ax_mps2 = max_ax_;
  s.min_ax_mps2 = min_ax_;
  s.max_ay_mps2 = max_ay_;
  s.max_slip_ratio_1 = max_slip_;
  s.yaw_rate_rms_error_radps = yaw_samples_ ? std::sqrt(yaw_err2_ / yaw_samples_) : 0.0;
  s.yaw_rate_rms_relative_1 = yaw_ref2_ > 0.0 ? std::sqrt(yaw_err2_ / yaw_ref2_) : 0.0;
  s.slip_band_fraction_1 = slip_samples_ ? static_cast<double>(slip_inside_) / slip_samples_ : 1.0;
}

}  // namespace codrive::sim
