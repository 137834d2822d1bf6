#pragma once
// log.csv's rows (LogRow), one per LLC tick, as a car records them: what its computer has (the
// newest estimate and its stamp, the estimate's own track position, the LLC's targets and
// commands, the torques sent to the inverters, the traction control's slip ratios, the safety
// state), and apart from it the plant's truth (pose, velocities, the lap monitor's track
// position and body excess, the torques at the wheels, the slip ratios).
#include <functional>
#include <vector>

#include "loop/executor.hpp"
#include "loop/lap_monitor.hpp"
#include "loop/loop_links.hpp"
#include "loop/run_summary.hpp"

namespace codrive::sim {

class LogObserver final : public Observer {
 public:
  /// track: the car's own (the estimate is projected onto it, warm-started as MPC-Curv does);
  /// every_ticks: a row after every that many base ticks (the LLC's period).
  LogObserver(const LoopLinks& links, const LapMonitor& laps, const track::ReferencePath& track, int every_ticks,
              std::vector<LogRow>& rows);
  bool observe(double t_s) override;

 private:
  const LoopLinks& links_;
  const LapMonitor& laps_;
  const track::ReferencePath& track_;
  double s_est_m_ = 0.0;  ///< warm start of the estimate's projection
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
