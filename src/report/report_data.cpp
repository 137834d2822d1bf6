#include "report/report_data.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "report/json_input.hpp"
#include "report/line_data.hpp"
#include "report/run_data.hpp"
#include "report/study_data.hpp"

namespace codrive::report {

namespace {
namespace fs = std::filesystem;

bool has(const std::string& dir, const std::string& file) { return fs::exists(dir + "/" + file); }

/// The TRO line a run tracked (raceline.csv beside its summary, or `fallback` for a directory
/// written before runs kept their line).
void addTroLine(nlohmann::json& page, const std::string& dir, const nlohmann::json& stack, const std::string& label,
                const std::string& fallback = "") {
  const std::string csv = has(dir, "raceline.csv") ? dir + "/raceline.csv" : fallback;
  if (csv.empty() || !fs::exists(csv)) return;
  nlohmann::json tro =
      troData(csv, label, stack["summary"].value("tro_lap_time_s", 0.0), stack.value("wheel_radius_m", 0.0));
  tro["stack"] = stack["name"];
  page["tro_lines"].push_back(tro);
}

std::string troLabel(const std::string& stack) { return stack == "baseline" ? "TRO without M_tv" : "TRO"; }
}  // namespace

nlohmann::json reportData(const std::string& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir, 0, "not a directory (expected the --out directory of a codrive run)");
  nlohmann::json page{{"kind", ""},    {"title", ""},       {"track", nullptr}, {"tro_lines", nlohmann::json::array()},
                      {"stacks", nlohmann::json::array()}, {"study", nullptr}};
  if (has(dir, "study.json")) {
    page["kind"] = "study";
    page["study"] = studyData(dir + "/study.json");
    page["title"] = "Monte Carlo study on " + page["study"]["settings"]["track"].get<std::string>();
    return page;
  }
  if (has(dir, "compare.json")) {
    const nlohmann::json compare = readJsonFile(dir + "/compare.json");
    page["kind"] = "compare";
    page["title"] = "TRO, the paper's stack, its baseline and codrive's full stack on " +
                    compare.value("track", std::string("the track"));
    for (const std::string stack : {"baseline", "paper", "full"}) {  // the ladder's order
      const std::string sub = dir + "/" + stack;
      if (!has(sub, "summary.json")) continue;
      page["stacks"].push_back(runData(sub));
      // the paper's stack tracks the full stack's TRO line unless its tuning differs: drawn once
      const bool own_line = stack != "paper" || compare.value("paper_tro_lap_time_s", 0.0) != compare.value("tro_lap_time_s", 0.0);
      if (own_line)
        addTroLine(page, sub, page["stacks"].back(), troLabel(stack), stack == "full" ? dir + "/tro/raceline.csv" : "");
      if (page["track"].is_null()) page["track"] = trackData(sub);
    }
    if (page["tro_lines"].empty() && has(dir, "tro/raceline.csv"))
      page["tro_lines"].push_back(troData(dir + "/tro/raceline.csv", "TRO", compare.value("tro_lap_time_s", 0.0), 0.0));
    if (page["track"].is_null()) page["track"] = trackData(dir + "/tro");
    if (page["stacks"].empty() && page["tro_lines"].empty())
      throw InputError(dir, 0, "compare.json without the outputs of its runs (full/summary.json, baseline/summary.json, tro/raceline.csv)");
    return page;
  }
  if (has(dir, "summary.json")) {
    page["kind"] = "simulate";
    nlohmann::json stack = runData(dir);
    page["title"] = "Closed-loop run of the " + stack["name"].get<std::string>() + " stack";
    if (stack["summary"].contains("track")) page["title"] = page["title"].get<std::string>() + " on " + stack["summary"]["track"].get<std::string>();
    addTroLine(page, dir, stack, troLabel(stack["name"]));
    page["stacks"].push_back(std::move(stack));
    page["track"] = trackData(dir);
    return page;
  }
  if (has(dir, "raceline.csv")) {
    page["kind"] = "optimize";
    double lap_time_s = 0.0;
    if (has(dir, "tro.json")) lap_time_s = readJsonFile(dir + "/tro.json").value("lap_time_s", 0.0);
    page["title"] = "Trajectory optimisation";
    page["tro_lines"].push_back(troData(dir + "/raceline.csv", "TRO", lap_time_s, 0.0));
    page["track"] = trackData(dir);
    return page;
  }
  throw InputError(dir, 0,
                   "no codrive run here: expected compare.json, summary.json, raceline.csv or study.json "
                   "(the --out directory of compare, simulate, optimize or study)");
}

}  // namespace codrive::report
