#pragma once
// Laps and the body's excess over the track edges (LapMonitor) from the plant's truth, and the
// end of the run: all laps driven, the car off the track by abort_excess_m, a non-finite plant
// state, or the time limit.
#include <string>

#include "loop/executor.hpp"
#include "loop/lap_monitor.hpp"
#include "loop/link.hpp"
#include "loop/messages.hpp"

namespace codrive::sim {

class LapObserver final : public Observer {
 public:
  /// Reads the truth link's newest report at once (the pose before the start).
  LapObserver(const track::ReferencePath& track, double edge_margin_m, double corner_length_m, double corner_width_m,
              const Link<PlantReport>& truth, int laps_wanted, double abort_excess_m, double t_max_s);
  bool observe(double t_s) override;

  const LapMonitor& monitor() const { return monitor_; }
  bool completed() const { return completed_; }
  const std::string& failure() const { return failure_; }
  /// Share of the requested laps driven (0..1).
  double fraction() const;

 private:
  LapMonitor monitor_;
  const Link<PlantReport>& truth_;
  double track_length_m_;
  int laps_wanted_;
  double abort_excess_m_, t_max_s_;
  bool completed_ = false;
  std::string failure_;
};

}  // namespace codrive::sim
