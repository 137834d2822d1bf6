#include "loop/observers/run_observers.hpp"

#include <algorithm>

namespace codrive::sim {

double runTimeLimit_s(const RaceSetup& race, const LoopOptions& opt) {
  return opt.max_time_s > 0.0 ? opt.max_time_s : 60.0 + 4.0 * opt.laps * std::max(race.tro.lap_time_s, 5.0);
}

RunObservers::RunObservers(const RaceSetup& race, const LoopOptions& opt, const LoopLinks& links, SlipBand slip,
                           double base_period_s, int log_every_ticks, RunSummary& summary)
    : race_(race),
      keep_log_(opt.keep_log),
      // laps, edges and cones are judged on the world, the real track (its edges, no margin)
      laps_(*race.world.track, 0.0, race.vehicle.corner_length_m, race.vehicle.corner_width_m, links.truth, opt.laps,
            opt.abort_excess_m, runTimeLimit_s(race, opt)),
      metrics_(links, slip.min_1, slip.max_1, base_period_s),
      log_(links, laps_.monitor(), *race.track, log_every_ticks, summary.log),
      progress_(opt.progress, [this] { return laps_.fraction(); }) {}

std::vector<Observer*> RunObservers::observers() {
  std::vector<Observer*> all{&laps_, &metrics_};
  if (keep_log_) all.push_back(&log_);
  all.push_back(&progress_);
  return all;
}

void RunObservers::attachTo(Executor& executor) {
  for (Observer* o : observers()) executor.observe(*o);
}

void RunObservers::writeTo(RunSummary& s, double t_end_s) const {
  s.stack = race_.stack.name;
  s.track = race_.track_name;
  s.map = race_.track->mapReport();
  s.tro_lap_time_s = race_.tro.lap_time_s;
  s.completed = laps_.completed();
  if (s.failure.empty()) s.failure = laps_.failure();
  metrics_.writeTo(s);
  s.close(laps_.monitor(), metrics_.mpcSolveTimes_s(), t_end_s,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count());
}

}  // namespace codrive::sim
