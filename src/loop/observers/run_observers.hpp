#pragma once
// What every closed loop records, whatever its plant: laps and the end of the run on the world
// (with the run's time limit), the figures, the log and progress, and the summary they make.
#include <chrono>
#include <vector>

#include "loop/executor.hpp"
#include "loop/loop_links.hpp"
#include "loop/loop_options.hpp"
#include "loop/observers/lap_observer.hpp"
#include "loop/observers/log_observer.hpp"
#include "loop/observers/metrics_observer.hpp"
#include "loop/race_setup.hpp"
#include "loop/run_summary.hpp"

namespace codrive::sim {

/// Simulated time at which a run ends: LoopOptions::max_time_s, or enough for the laps at a
/// quarter of the TRO's pace plus a minute.
double runTimeLimit_s(const RaceSetup& race, const LoopOptions& options);

/// The slip band of the traction control the metrics count samples inside of.
struct SlipBand {
  double min_1 = 0.0, max_1 = 0.0;
};

class RunObservers {
 public:
  /// base_period_s: the executor's tick; log_every_ticks: a log row after that many ticks.
  /// The log's rows go to summary.log (when options.keep_log).
  RunObservers(const RaceSetup& race, const LoopOptions& options, const LoopLinks& links, SlipBand slip,
               double base_period_s, int log_every_ticks, RunSummary& summary);
  /// Laps first: the observers added after it may read its lap monitor.
  void attachTo(Executor& executor);
  /// The same observers in the same order, for another executor.
  std::vector<Observer*> observers();
  const LapObserver& laps() const { return laps_; }

  /// The summary's common part: the race, completion, the figures, laps and timing (the
  /// plant's own part first: close() counts its contacts per lap).
  void writeTo(RunSummary& summary, double t_end_s) const;

 private:
  const RaceSetup& race_;
  bool keep_log_;
  LapObserver laps_;
  MetricsObserver metrics_;
  LogObserver log_;
  ProgressObserver progress_;
  std::chrono::steady_clock::time_point wall0_ = std::chrono::steady_clock::now();
};

}  // namespace codrive::sim
