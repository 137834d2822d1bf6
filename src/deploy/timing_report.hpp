#pragma once
// The wall-clock executor's timings as summary.json's `wall_clock.components`.
#include <vector>

#include "loop/run_summary.hpp"
#include "realtime/wall_clock_executor.hpp"

namespace codrive::deploy {

std::vector<sim::RealtimeComponent> realtimeComponents(const std::vector<rt::ComponentTiming>& timings);

}  // namespace codrive::deploy
