#pragma once
// The run's figures from the messages: accelerations and the traction-control slip band (plant
// truth, above 3 m/s), yaw-rate tracking (LLC targets against the true yaw rate), MPC and LLC
// timing, MPC failures, safety take-overs and their duration, and the braking energy
// (regeneration and friction brakes, from the plant's torques and wheel speeds).
#include <vector>

#include "loop/executor.hpp"
#include "loop/loop_links.hpp"
#include "loop/run_summary.hpp"

namespace codrive::sim {

class MetricsObserver final : public Observer {
 public:
  /// slip band of the traction control [slip_min, slip_max] (a sample within 0.02 counts inside).
  MetricsObserver(const LoopLinks& links, double slip_min_1, double slip_max_1, double base_period_s);
  bool observe(double t_s) override;
  /// Writes the figures into the summary (laps and timing totals are the summary's close()).
  void writeTo(RunSummary& summary) const;
  const std::vector<double>& mpcSolveTimes_s() const { return mpc_times_s_; }

 private:
  const LoopLinks& links_;
  double slip_lo_, slip_hi_, dt_s_;
  std::uint64_t plans_ = 0, targets_ = 0, llc_ticks_ = 0, plant_reports_ = 0;
  double last_plant_s_ = 0.0;
  BrakingEnergy braking_;
  std::vector<double> mpc_times_s_, llc_times_s_;
  std::vector<MpcStepRecord> mpc_steps_;
  int mpc_failures_ = 0, emergency_activations_ = 0;
  std::array<int, solver::kSqpStatusCount> mpc_outcomes_{};
  long qp_iterations_ = 0;
  int qp_iterations_max_ = 0;
  bool in_emergency_ = false;
  double emergency_time_s_ = 0.0;
  TakeOver first_cause_ = TakeOver::kNone;
  double final_speed_mps_ = 0.0;
  double yaw_err2_ = 0.0, yaw_ref2_ = 0.0;
  long yaw_samples_ = 0, slip_samples_ = 0, slip_inside_ = 0;
  double max_ax_ = 0.0, min_ax_ = 0.0, max_ay_ = 0.0, max_slip_ = 0.0;
};

}  // namespace codrive::sim
