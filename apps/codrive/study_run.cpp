#include "study_run.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <thread>

#include "bundled_tracks.hpp"
#include "core/error.hpp"
#include "data_paths.hpp"
#include "report/output_file.hpp"
#include "report/summary_writer.hpp"
#include "sim/car/car_params.hpp"
#include "loop/scoring.hpp"

namespace codrive::app {

void addStudyOptions(CLI::App* sub, StudyRunOptions& o) {
  addTrackVehicleOptions(sub, o.tv);
  sub->add_option("--runs", o.runs, "number of perturbed cars (required)")->check(CLI::Range(1, 1000000));
  sub->add_option("--laps", o.laps, "laps per run, lap 1 from standstill (required)")->check(CLI::Range(1, 1000));
  sub->add_option("--stack", o.stack,
                  "stacks of --stacks-config as a comma list in ladder order (e.g. baseline,paper,full), all "
                  "(every stack of the file) or both (full,baseline)")
      ->capture_default_str();
  sub->add_flag("--ablate", o.ablate, "also each listed stack without each of its aids in turn, named <stack>-<aid> (default: off)");
  sub->add_option("--stacks-config", o.stacks_file,
                  "the stacks: LLC, aids, grip share and margin of each (default: config/stacks.yaml)");
  sub->add_option("--seed", o.seed,
                  "study seed: run i's car and noise depend on (seed, i) only; the tuning_seeds of --config are "
                  "for tuning (study.json settings.seed_purpose)")
      ->capture_default_str();
  sub->add_option("--mode", o.mode,
                  "random: each range of --config drawn uniformly; corners: each varying range at its min or max "
                  "by a resolution IV two-level design (--runs a power of two >= 2 x the ranges that vary)")
      ->check(CLI::IsMember({"random", "corners"}))
      ->capture_default_str();
  sub->add_option("--jobs", o.jobs, "runs in parallel (default: the number of cores)")->check(CLI::Range(1, 1024));
  sub->add_option("--shard", o.shard, "K/M: only the runs i with i % M == K - 1 (1-based K)")->capture_default_str();
  sub->add_option("--noise", o.noise, "sensor noise on|off")->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  sub->add_flag("--keep-runs", o.keep_runs, "also write each run's summary.json and log.csv to DIR/runs/ID_STACK/ (default: off)");
  sub->add_option("--config", o.config_file, "perturbation ranges (default: config/study.yaml)");
  sub->add_option("--map", o.map_file,
                  "the map the stacks plan on (default: the --track file, the world the cars are scored in)");
  sub->add_option("--scoring-config", o.scoring_file, "the penalties of a scored lap (default: config/scoring.yaml)");
  sub->add_option("--mpc-config", o.mpc_file, "MPC-Curv tuning (default: config/mpc.yaml)");
  sub->add_option("--llc-config", o.llc_file, "LLC tuning (default: config/llc.yaml)");
  addTroOptions(sub, o.tro);
  sub->add_option("--out", o.out, "output directory (study.json; created if missing)");
}

namespace {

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

/// --stack: "all" (every stack of the file, in its order), "both" (full, baseline) or a comma
/// list of names; --ablate adds each listed stack without each of its aids in turn (one that
/// equals a listed stack, e.g. baseline+aids without its one aid, is left out).
std::vector<sim::StackSpec> studyStacks(const StudyRunOptions& o, const RunConfig& c) {
  std::vector<sim::StackSpec> stacks;
  if (o.stack == "all") {
    stacks = c.stacks;
  } else {
    const std::string list = o.stack == "both" ? "full,baseline" : o.stack;
    std::size_t begin = 0;
    while (begin <= list.size()) {
      const std::size_t end = std::min(list.find(',', begin), list.size());
      const std::string name = list.substr(begin, end - begin);
      if (name.empty()) throw InputError("", 0, "--stack: an empty name in '" + o.stack + "'");
      for (const sim::StackSpec& s : stacks)
        if (s.name == name) throw InputError("", 0, "--stack: '" + name + "' given twice");
      stacks.push_back(stackOf(c, name));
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

}  // namespace

nlohmann::json runStudyFrom(const StudyRunOptions& o, const study::StudyProgress& progress) {
  if (o.runs < 1) throw InputError("", 0, "study: --runs N (N >= 1) is required");
  if (o.laps < 1) throw InputError("", 0, "study: --laps L (L >= 1) is required");
  if (o.keep_runs && o.out.empty()) throw InputError("", 0, "study: --keep-runs needs --out DIR");
  // every file read once, here; the workers share what was read
  const RunConfig c = loadRunConfig(o, announceTrack(o.tv).file);
  const std::string config_file = o.config_file.empty() ? dataPath("config/study.yaml") : o.config_file;
  study::StudyOptions s;
  s.race = raceInputsOf(c, o.tv, {});  // the track margin NaN unless given: each stack's own
  s.car = carInputsOf(c);
  s.config = study::loadStudyConfig(config_file);
  s.map_file = c.files.map;
  s.scoring = c.scoring;
  s.runs = o.runs;
  s.laps = o.laps;
  s.stacks = studyStacks(o, c);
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
  study::checkStudyMode(s.config, s.mode, s.runs);
  if (!o.out.empty()) report::ensureDirectory(o.out);
  std::cerr << "codrive: study of " << s.runs << " runs x " << s.laps << " laps on " << c.files.track << " (shard "
            << s.shard_index << "/" << s.shard_count << ", " << s.jobs << " jobs), ranges from " << config_file
            << "\n";
  const nlohmann::json result = study::runStudy(s, progress);
  if (!o.out.empty()) writeStudy(result, o.out);
  return result;
}

void writeStudy(const nlohmann::json& study, const std::string& dir) {
  report::ensureDirectory(dir);
  std::ofstream out = report::openOutput(dir + "/study.json");
  out << study.dump(2) << "\n";
}

}  // namespace codrive::app
