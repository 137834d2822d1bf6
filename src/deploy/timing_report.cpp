#include "deploy/timing_report.hpp"

namespace codrive::deploy {

std::vector<sim::RealtimeComponent> realtimeComponents(const std::vector<rt::ComponentTiming>& timings) {
  std::vector<sim::RealtimeComponent> out;
  for (const rt::ComponentTiming& t : timings)
    out.push_back({t.name, t.period_s, t.ticks, t.misses, t.lateness.p50_s, t.lateness.p99_s, t.lateness.max_s,
                   t.compute.p50_s, t.compute.p99_s, t.compute.max_s});
  return out;
}

}  // namespace codrive::deploy
