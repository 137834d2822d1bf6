// codrive study: a Monte Carlo study of the stacks on perturbed plants (study.json), and
// codrive study merge: the shards of one study into its unsharded result.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include "command.hpp"
#include "core/error.hpp"
#include "study/study.hpp"
#include "study_run.hpp"

namespace codrive::app {

namespace {

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
};

std::string fmt(const nlohmann::json& v, const char* unit) {
  if (!v.is_number()) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.3f%s", v.get<double>(), unit);
  return b;
}

std::string intervalText(const nlohmann::json& m, double scale, const char* unit) {
  if (!m.is_object()) return "-";
  char b[128];
  auto v = [scale](const nlohmann::json& x) { return x.is_number() ? scale * x.get<double>() : NAN; };
  std::snprintf(b, sizeof b, "%+.3f%s [%+.3f, %+.3f]", v(m.at("mean")), unit, v(m.at("low")), v(m.at("high")));
  return b;
}

void printStacks(const nlohmann::json& study) {
  for (const std::string& name : study.at("settings").at("stacks").get<std::vector<std::string>>()) {
    const nlohmann::json& s = study.at("stacks").at(name);
    std::printf("%-8s completion %5.1f %% (%d of %d runs), best lap mean %s, std %s (TRO %s)\n", name.c_str(),
                100.0 * s.at("completion_rate").get<double>(), s.at("completed_runs").get<int>(),
                s.at("runs").get<int>(), fmt(s.at("best_lap_mean_s"), " s").c_str(),
                fmt(s.at("best_lap_std_s"), " s").c_str(), fmt(s.at("tro_lap_time_s"), " s").c_str());
    std::printf("%-8s cones hit %d, off-courses %d, clean runs %d; best scored lap mean %s\n", "",
                s.at("cones_hit").get<int>(), s.at("off_courses").get<int>(), s.at("clean_runs").get<int>(),
                fmt(s.at("best_scored_lap_mean_s"), " s").c_str());
  }
  if (study.contains("ladder") && study.at("ladder").contains("rungs")) {
    const nlohmann::json& ladder = study.at("ladder");
    std::printf("ladder, paired against %s (95 %% intervals):\n", ladder.at("reference").get<std::string>().c_str());
    for (const nlohmann::json& r : ladder.at("rungs")) {
      const nlohmann::json& v = r.at("vs_reference");
      if (!v.is_object()) continue;
      std::printf("  %-28s completion %s, best lap %s (%d cars), gap closed %s\n",
                  r.at("stack").get<std::string>().c_str(), intervalText(v.at("completion_diff_1"), 100.0, " %").c_str(),
                  intervalText(v.at("best_lap_diff_s"), 1.0, " s").c_str(), v.at("both_completed").get<int>(),
                  intervalText(v.at("gap_share_closed_1"), 100.0, " %").c_str());
    }
  }
  int failures = 0, left = 0;
  double mpc_max = 0.0;
  for (const nlohmann::json& r : study.at("runs")) {
    failures += r.at("mpc_failures").get<int>();
    left += r.at("left_track").get<bool>();
    mpc_max = std::max(mpc_max, r.at("mpc_max_ms").get<double>());
  }
  std::printf("runs that left the track: %d; MPC failures: %d; slowest MPC step %.2f ms\n", left, failures, mpc_max);
}

study::StudyProgress studyProgress() {
  const bool tty = isatty(fileno(stderr));
  return [tty](const nlohmann::json& r, int done, int total) {
    if (tty) {
      const int bar = total ? 25 * done / total : 25;
      std::fprintf(stderr, "\rstudy      [%-25s] %d/%d runs", std::string(bar, '=').c_str(), done, total);
      if (done == total) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "study: %d/%d run %d %s: %d laps, best %s, %s, MPC max %.1f ms, %d failures%s%s\n", done,
                   total, r.at("id").get<int>(), r.at("stack").get<std::string>().c_str(),
                   r.at("laps_completed").get<int>(), fmt(r.at("best_lap_s"), " s").c_str(),
                   r.at("left_track").get<bool>() ? "LEFT THE TRACK" : "on track", r.at("mpc_max_ms").get<double>(),
                   r.at("mpc_failures").get<int>(), r.at("failure").get<std::string>().empty() ? "" : ": ",
                   r.at("failure").get<std::string>().c_str());
    }
    std::fflush(stderr);
  };
}

int runStudyCommand(const StudyRunOptions& o) {
  if (o.out.empty()) throw InputError("", 0, "study: --out DIR is required");
  const nlohmann::json result = runStudyFrom(o, studyProgress());
  std::printf("ranges (%s, seed %s for %s):", o.mode == "corners" ? "at their ends, corners design" : "uniform",
              std::to_string(o.seed).c_str(), result.at("settings").at("seed_purpose").get<std::string>().c_str());
  for (const auto& [name, r] : result.at("settings").at("ranges").items()) {
    if (r.is_object())
      std::printf(" %s [%g, %g]", name.c_str(), r.at("min").get<double>(), r.at("max").get<double>());
    else
      std::printf(" %s %s", name.c_str(), r.get<std::string>().c_str());
  }
  std::printf("\n");
  printStacks(result);
  std::printf("wall time %.1f s on %d jobs\n", result.at("timing").at("wall_time_s").get<double>(),
              result.at("timing").at("jobs").get<int>());
  return 0;
}

int runMergeCommand(const MergeOptions& o) {
  std::vector<std::pair<std::string, nlohmann::json>> shards;
  for (const std::string& dir : o.dirs) {
    const std::string file = dir + "/study.json";
    std::ifstream in(file);
    if (!in) throw InputError(file, 0, "cannot read the shard's study.json");
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) throw InputError(file, 0, "not valid JSON");
    shards.emplace_back(file, std::move(j));
  }
  nlohmann::json merged;
  try {
    merged = study::mergeStudies(shards);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("", 0, std::string("study merge: a shard lacks a field: ") + e.what());
  }
  printStacks(merged);
  writeStudy(merged, o.out);
  return 0;
}

}  // namespace

void addStudyCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("study", "Monte Carlo study of the stacks on perturbed plants (study.json)");
  auto o = std::make_shared<StudyRunOptions>();
  auto m = std::make_shared<MergeOptions>();
  addStudyOptions(sub, *o);
  // required of a study, not of study merge (which has its own): checked when the study runs
  sub->get_option("--out")->description("output directory (study.json; created if missing; required)");
  auto* merge = sub->add_subcommand("merge", "merge the shards of one study into its unsharded study.json");
  merge->add_option("dirs", m->dirs, "shard directories (each with study.json)")->required();
  merge->add_option("--out", m->out, "output directory (created if missing)")->required();
  sub->require_subcommand(0, 1);
  merge->callback([&action, m] { action = [m] { return runMergeCommand(*m); }; });
  sub->callback([&action, o, merge] {
    if (!merge->parsed()) action = [o] { return runStudyCommand(*o); };
  });
}

}  // namespace codrive::app
