#pragma once
// The page's data of a Monte Carlo study (study.json of `codrive study`).
#include <string>

#include <nlohmann/json.hpp>

namespace codrive::report {

/// {settings, stacks: {name: {runs, completed_runs, completion_rate, best_lap_mean_s,
/// best_lap_std_s, tro_lap_time_s}}, runs: [{id, stack, completed, left_track, laps_completed,
/// best_lap_s, lap_times_s, failure, emergency_activations, mpc_failures, mpc_max_ms}]}.
/// InputError naming the file for a missing or mistyped key.
nlohmann::json studyData(const std::string& study_json);

}  // namespace codrive::report
