#pragma once
// log.csv's rows (LogRow), one per LLC tick: the plant's truth and the lap monitor's track
// position, the LLC's targets and commands, the torques sent to the motors, the safety state.
#include <functional>
#include <vector>

#include "sim/closed_loop/executor.hpp"
#include "sim/closed_loop/lap_monitor.hpp"
#include "sim/closed_loop/loop_links.hpp"
#include "sim/closed_loop/run_summary.hpp"

namespace codrive::sim {

class LogObserver final : public Observer {
 public:
  /// every_ticks: a row after every that many base ticks (the LLC's period).
  LogObserver(const LoopLinks& links, const LapMonitor& laps, int every_ticks, std::vector<LogRow>& rows);
  bool observe(double t_s) override;

 private:
  const LoopLinks& links_;
  const LapMonitor& laps_;
  int every_;
  long calls_ = 0;
  std::vector<LogRow>& rows_;
};

/// Calls progress(fraction) once a simulated second.
class ProgressObserver final : public Observer {
 public:
  ProgressObserver(std::function<void(double)> progress, std::function<double()> fraction)
      : progress_(std::move(progress)), fraction_(std::move(fraction)) {}
  bool observe(double t_s) override;

 private:
  std::function<void(double)> progress_;
  std::function<double()> fraction_;
  double next_s_ = 0.0;
};

}  // namespace codrive::sim
