#include "report/study_data.hpp"

#include "report/json_input.hpp"

namespace codrive::report {

namespace {
/// Informative keys the page shows as they are (null when absent).
nlohmann::json optional(const nlohmann::json& j, const char* key) { return j.contains(key) ? j[key] : nullptr; }
}  // namespace

nlohmann::json studyData(const std::string& path) {
  using Kind = nlohmann::json::value_t;
  const nlohmann::json study = readJsonFile(path);
  const nlohmann::json& settings = member(study, "settings", Kind::object, path);
  nlohmann::json j{{"settings",
                    {{"track", member(settings, "track", Kind::string, path, "settings")},
                     {"laps", member(settings, "laps", Kind::number_integer, path, "settings")},
                     {"runs", member(settings, "runs", Kind::number_integer, path, "settings")},
                     {"seed", optional(settings, "seed")},
                     {"noise", optional(settings, "noise")},
                     {"track_length_m", optional(settings, "track_length_m")}}},
                   {"stacks", nlohmann::json::object()},
                   {"runs", nlohmann::json::array()},
                   {"ladder", optional(study, "ladder")}};
  for (const auto& [name, s] : member(study, "stacks", Kind::object, path).items()) {
    const std::string where = "stacks." + name;
    nlohmann::json out;
    for (const char* key : {"runs", "completed_runs", "completion_rate", "tro_lap_time_s"})
      out[key] = member(s, key, Kind::number_float, path, where);
    for (const char* key : {"best_lap_mean_s", "best_lap_std_s", "cones_hit", "off_courses", "clean_runs",
                            "best_scored_lap_mean_s"})
      out[key] = optional(s, key);
    j["stacks"][name] = out;
  }
  const nlohmann::json& runs = member(study, "runs", Kind::array, path);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const nlohmann::json& r = runs[i];
    const std::string where = "runs[" + std::to_string(i) + "]";
    j["runs"].push_back({{"id", member(r, "id", Kind::number_integer, path, where)},
                         {"stack", member(r, "stack", Kind::string, path, where)},
                         {"completed", member(r, "completed", Kind::boolean, path, where)},
                         {"left_track", member(r, "left_track", Kind::boolean, path, where)},
                         {"laps_completed", member(r, "laps_completed", Kind::number_integer, path, where)},
                         {"best_lap_s", optional(r, "best_lap_s")},  // null without a flying lap
                         {"lap_times_s", member(r, "lap_times_s", Kind::array, path, where)},
                         {"failure", optional(r, "failure")},
                         {"emergency_activations", optional(r, "emergency_activations")},
                         {"mpc_failures", optional(r, "mpc_failures")},
                         {"mpc_max_ms", optional(r, "mpc_max_ms")},
                         {"cones_hit", optional(r, "cones_hit")},
                         {"off_courses", optional(r, "off_courses")},
                         {"best_scored_lap_s", optional(r, "best_scored_lap_s")}});
  }
  return j;
}

}  // namespace codrive::report
