#include "loop/run_summary.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::sim {

TimingStats TimingStats::of(std::vector<double> s) {
  TimingStats t;
  t.count = static_cast<int>(s.size());
  if (s.empty()) return t;
  std::sort(s.begin(), s.end());
  auto pct = [&](double q) { return 1e3 * s[std::min(s.size() - 1, static_cast<std::size_t>(q * (s.size() - 1) + 0.5))]; };
  t.median_ms = pct(0.5);
  t.p99_ms = pct(0.99);
  t.max_ms = 1e3 * s.back();
  double sum = 0.0;
  for (double v : s) sum += v;
  t.mean_ms = 1e3 * sum / s.size();
  return t;
}

void RunSummary::finalise() {
  left_track = false;
  max_abs_n_excess_m = 0.0;
  double sum = 0.0;
  int flying = 0;
  best_lap_s = 0.0;
  for (const LapRecord& l : laps) {
    left_track = left_track || l.left_track;
    max_abs_n_excess_m = std::max(max_abs_n_excess_m, l.max_abs_n_excess_m);
    if (l.lap >= 2) {
      sum += l.time_s;
      ++flying;
      best_lap_s = (flying == 1) ? l.time_s : std::min(best_lap_s, l.time_s);
    }
  }
  mean_lap_s = flying ? sum / flying : 0.0;
  double scored_sum = 0.0;
  best_scored_lap_s = 0.0;
  for (const LapRecord& l : laps)
    if (l.lap >= 2) {
      scored_sum += l.scored_time_s;
      best_scored_lap_s = best_scored_lap_s == 0.0 ? l.scored_time_s : std::min(best_scored_lap_s, l.scored_time_s);
    }
  mean_scored_lap_s = flying ? scored_sum / flying : 0.0;
}

void RunSummary::close(const LapMonitor& monitor, std::vector<double> mpc_times_s, double sim_time, double wall_time) {
  laps = monitor.laps();
  for (LapRecord& l : laps) {
    l.cones_hit = static_cast<int>(std::count_if(contacts.begin(), contacts.end(), [&](const ConeContact& c) { return c.lap == l.lap; }));
    l.off_courses = static_cast<int>(std::count_if(off_courses.begin(), off_courses.end(), [&](const OffCourse& o) { return o.lap == l.lap; }));
    l.scored_time_s = l.time_s + l.cones_hit * scoring.cone_down_or_out_s + l.off_courses * scoring.off_course_s;
  }
  mpc = TimingStats::of(std::move(mpc_times_s));
  sim_time_s = sim_time;
  wall_time_s = wall_time;
  realtime_factor = sim_time_s / std::max(wall_time_s, 1e-9);
  finalise();
  left_track = left_track || monitor.maxExcess() > 0.0;
  max_abs_n_excess_m = std::max(max_abs_n_excess_m, monitor.maxExcess());
}

}  // namespace codrive::sim
