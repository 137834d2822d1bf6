#pragma once
// The page's data of one closed-loop run (a `simulate` directory, or a stack's directory of
// `compare`), thinned from the 200 Hz log.
#include <string>

#include <nlohmann/json.hpp>

namespace codrive::report {

/// From dir/summary.json, log.csv and mpc_steps.csv (the last two optional):
/// {name, summary, laps, best_lap, traces (per lap over s), line (the best lap on the map),
///  gg, replay, mpc, friction, wheel_radius_m}. InputError naming file and line for a bad or
/// truncated file.
nlohmann::json runData(const std::string& dir);

}  // namespace codrive::report
