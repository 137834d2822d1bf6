// codrive study: a Monte Carlo study of the stacks on perturbed plants (study.json), and
// codrive study merge: the shards of one study into its unsharded result.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "bundled_tracks.hpp"
#include "command.hpp"
#include "sim/closed_loop/scoring.hpp"
#include "core/error.hpp"
#include "report/output_file.hpp"
#include "report/summary_writer.hpp"
#include "sim/car/car_params.hpp"
#include "study/study.hpp"
#include "track_options.hpp"
#include "tro_options.hpp"

namespace codrive::app {

namespace {

struct StudyCliOptions {
  TrackVehicleOptions tv;
  int runs = 0, laps = 0;
  std::string stack = "all";
  bool ablate = false;
  std::string stacks_file;
  std::uint64_t seed = 1;
  std::string mode = "random";
  int jobs = 0;
  std::string shard = "1/1";
  std::string noise = "on";
  bool keep_runs = false;
  std::string config_file, mpc_file, llc_file;
  std::string map_file, scoring_file;
  TroOptions tro;
  std::string out;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
};

void parseShard(const std::string& text, int& k, int& m) {
  const std::size_t slash = text.find('/');
  try {
    std::size_t used = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    k = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("K");
    m = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("M");
  } catch (const std::exception&) {
    throw InputError("", 0, "--shard must be K/M (e.g. 2/4), not '" + text + "'");
  }
  if (m < 1 || k < 1 || k > m) throw InputError("", 0, "--shard K/M needs 1 <= K <= M, not '" + text + "'");
}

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

void writeStudy(const nlohmann::json& study, const std::string& dir) {
  report::ensureDirectory(dir);
  std::ofstream out = report::openOutput(dir + "/study.json");
  out << study.dump(2) << "\n";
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

/// --stack: "all" (every stack of the file, in its order), "both" (full, baseline) or a comma
/// list of names; --ablate adds each listed stack without each of its aids in turn (one that
/// equals a listed stack, e.g. baseline+aids without its one aid, is left out).
std::vector<sim::StackSpec> studyStacks(const StudyCliOptions& o) {
  const std::string file = o.stacks_file.empty() ? dataPath("config/stacks.yaml") : o.stacks_file;
  std::vector<sim::StackSpec> stacks;
  if (o.stack == "all") {
    stacks = sim::loadStacks(file);
  } else {
    const std::string list = o.stack == "both" ? "full,baseline" : o.stack;
    std::size_t begin = 0;
    while (begin <= list.size()) {
      const std::size_t end = std::min(list.find(',', begin), list.size());
      const std::string name = list.substr(begin, end - begin);
      if (name.empty()) throw InputError("", 0, "--stack: an empty name in '" + o.stack + "'");
      for (const sim::StackSpec& s : stacks)
        if (s.name == name) throw InputError("", 0, "--stack: '" + name + "' given twice");
      stacks.push_back(sim::loadStack(file, name));
      begin = end + 1;
    }
  }
  if (o.ablate) {
    const std::vector<sim::StackSpec> listed = stacks;
    for (const sim::StackSpec& s : listed)
      for (const sim::StackSpec& a : sim::ablations(s)) {
        bool same = false;
        for (const sim::StackSpec& t : stacks) {
          bool same_aids = true;
          for (const char* aid : sim::kAidNames) same_aids = same_aids && aidOn(t.aids, aid) == aidOn(a.aids, aid);
          same = same || t.name == a.name || (t.baseline_llc == a.baseline_llc && sim::plansAlike(t, a) && same_aids);
        }
        if (!same) stacks.push_back(a);
      }
  }
  return stacks;
}

int runStudyCommand(const StudyCliOptions& o) {
  if (o.runs < 1) throw InputError("", 0, "study: --runs N (N >= 1) is required");
  if (o.laps < 1) throw InputError("", 0, "study: --laps L (L >= 1) is required");
  if (o.out.empty()) throw InputError("", 0, "study: --out DIR is required");
  study::StudyOptions s;
  s.track_file = announceTrack(o.tv);
  s.vehicle_file = vehiclePath(o.tv);
  s.mpc_file = o.mpc_file.empty() ? dataPath("config/mpc.yaml") : o.mpc_file;
  s.llc_file = o.llc_file.empty() ? dataPath("config/llc.yaml") : o.llc_file;
  s.tro_file = troConfigPath(o.tro);
  s.tro_solver = o.tro.solver;
  s.config_file = o.config_file.empty() ? dataPath("config/study.yaml") : o.config_file;
  s.map_file = o.map_file.empty() ? "" : resolveTrackArgument(o.map_file);
  s.scoring = sim::loadScoringSettings(o.scoring_file.empty() ? dataPath("config/scoring.yaml") : o.scoring_file);
  s.track_margin_m = o.tv.track_margin_m;  // NaN unless given: each stack's own
  s.vmax_mps = o.tv.vmax_mps;
  s.runs = o.runs;
  s.laps = o.laps;
  s.stacks = studyStacks(o);
  s.seed = o.seed;
  s.mode = o.mode;
  s.jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  s.noise = o.noise == "on";
  parseShard(o.shard, s.shard_index, s.shard_count);
  if (o.keep_runs)
    s.on_run = [dir = o.out](int id, const std::string& stack, const sim::RunSummary& run) {
      const std::string run_dir = dir + "/runs/" + std::to_string(id) + "_" + stack;
      report::ensureDirectory(run_dir);
      report::writeSummaryJson(run, run_dir + "/summary.json");
      report::writeLogCsv(run, run_dir + "/log.csv");
    };
  // bad input before anything is printed
  study::checkStudyMode(study::loadStudyConfig(s.config_file), s.mode, s.runs);
  sim::loadCarParams(s.vehicle_file);
  report::ensureDirectory(o.out);
  std::cerr << "codrive: study of " << s.runs << " runs x " << s.laps << " laps on " << s.track_file << " (shard "
            << s.shard_index << "/" << s.shard_count << ", " << s.jobs << " jobs), ranges from " << s.config_file
            << "\n";
  const nlohmann::json result = study::runStudy(s, studyProgress());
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
  writeStudy(result, o.out);
  return 0;
}

int runMergeCommand(const StudyCliOptions& o) {
  std::vector<std::pair<std::string, nlohmann::json>> shards;
  for (const std::string& dir : o.merge_dirs) {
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
  writeStudy(merged, o.merge_out);
  return 0;
}

}  // namespace

void addStudyCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("study", "Monte Carlo study of the stacks on perturbed plants (study.json)");
  auto o = std::make_shared<StudyCliOptions>();
  addTrackVehicleOptions(sub, o->tv);
  sub->add_option("--runs", o->runs, "number of perturbed cars (required)")->check(CLI::Range(1, 1000000));
  sub->add_option("--laps", o->laps, "laps per run, lap 1 from standstill (required)")->check(CLI::Range(1, 1000));
  sub->add_option("--stack", o->stack,
                  "stacks of --stacks-config as a comma list in ladder order (e.g. baseline,paper,full), all "
                  "(every stack of the file) or both (full,baseline)")
      ->capture_default_str();
  sub->add_flag("--ablate", o->ablate, "also each listed stack without each of its aids in turn, named <stack>-<aid> (default: off)");
  sub->add_option("--stacks-config", o->stacks_file,
                  "the stacks: LLC, aids, grip share and margin of each (default: config/stacks.yaml)");
  sub->add_option("--seed", o->seed,
                  "study seed: run i's car and noise depend on (seed, i) only; the tuning_seeds of --config are "
                  "for tuning (study.json settings.seed_purpose)")
      ->capture_default_str();
  sub->add_option("--mode", o->mode,
                  "random: each range of --config drawn uniformly; corners: each varying range at its min or max "
                  "by a resolution IV two-level design (--runs a power of two >= 2 x the ranges that vary)")
      ->check(CLI::IsMember({"random", "corners"}))
      ->capture_default_str();
  sub->add_option("--jobs", o->jobs, "runs in parallel (default: the number of cores)")->check(CLI::Range(1, 1024));
  sub->add_option("--shard", o->shard, "K/M: only the runs i with i % M == K - 1 (1-based K)")->capture_default_str();
  sub->add_option("--noise", o->noise, "sensor noise on|off")->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  sub->add_flag("--keep-runs", o->keep_runs, "also write each run's summary.json and log.csv to DIR/runs/ID_STACK/ (default: off)");
  sub->add_option("--config", o->config_file, "perturbation ranges (default: config/study.yaml)");
  sub->add_option("--map", o->map_file,
                  "the map the stacks plan on (default: the --track file, the world the cars are scored in)");
  sub->add_option("--scoring-config", o->scoring_file, "the penalties of a scored lap (default: config/scoring.yaml)");
  sub->add_option("--mpc-config", o->mpc_file, "MPC-Curv tuning (default: config/mpc.yaml)");
  sub->add_option("--llc-config", o->llc_file, "LLC tuning (default: config/llc.yaml)");
  addTroOptions(sub, o->tro);
  sub->add_option("--out", o->out, "output directory (study.json; created if missing; required)");
  auto* merge = sub->add_subcommand("merge", "merge the shards of one study into its unsharded study.json");
  merge->add_option("dirs", o->merge_dirs, "shard directories (each with study.json)")->required();
  merge->add_option("--out", o->merge_out, "output directory (created if missing)")->required();
  sub->require_subcommand(0, 1);
  merge->callback([&action, o] { action = [o] { return runMergeCommand(*o); }; });
  sub->callback([&action, o, merge] {
    if (!merge->parsed()) action = [o] { return runStudyCommand(*o); };
  });
}

}  // namespace codrive::app
