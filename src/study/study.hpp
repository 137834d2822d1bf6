#pragma once
// codrive study: a Monte Carlo study of the closed loop under model mismatch. Run i drives the
// four-wheel plant perturbed by draw i (perturbation.hpp) with each requested stack; TRO is
// solved once per stack and shared read-only by all runs, which go in parallel on a small pool
// of threads. The result is study.json (docs/file-formats.md); shards of one study merge into
// exactly the result of the unsharded study.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "loop/closed_loop.hpp"
#include "loop/run_summary.hpp"
#include "loop/stack_spec.hpp"
#include "study/study_config.hpp"
#include "track/track_options.hpp"

namespace codrive::study {

/// A study as the caller read its files: every worker shares these, read-only.
struct StudyOptions {
  /// Each stack's race is prepared from these (the stack set per stack; the track margin NaN:
  /// each stack's own).
  sim::RaceInputs race;
  sim::CarInputs car;          ///< the nominal car, which each run perturbs, and the LLC's tuning
  StudyConfig config;          ///< the perturbation ranges (config/study.yaml)
  std::string map_file;        ///< the name of the map the stacks plan on, for study.json ("": the track)
  sim::ScoringSettings scoring;  ///< the penalties of a scored lap
  int runs = 1;
  int laps = 1;
  /// "random": each range drawn uniformly; "corners": each varying range at its min or max by
  /// the resolution IV design of corner_design.hpp (runs a power of two >= 2 x the varying ranges).
  std::string mode = "random";
  std::vector<sim::StackSpec> stacks;  ///< the ladder's rungs, in order (names unique)
  std::uint64_t seed = 1;
  int jobs = 1;
  int shard_index = 1, shard_count = 1;     ///< 1-based K of M: the runs i with i % M == K - 1
  bool noise = true;
  /// Called (concurrently, from the run's worker thread) with each finished run's summary and log,
  /// e.g. to write them (`--keep-runs`); empty: runs keep no log.
  std::function<void(int id, const std::string& stack, const sim::RunSummary& run)> on_run;
};

/// Called (serialised) after each finished run with its JSON, the runs done and the total.
using StudyProgress = std::function<void(const nlohmann::json& run, int done, int total)>;

/// A mode other than random or corners, or a corners study whose runs cannot hold its varying
/// ranges -> InputError naming the runs needed.
void checkStudyMode(const StudyConfig& config, const std::string& mode, int runs);

/// Runs the study (its shard) and returns study.json. Bad input -> InputError.
nlohmann::json runStudy(const StudyOptions& options, const StudyProgress& progress = {});

/// Sorts the runs (by id, then stack in settings order) and computes `stacks` and `ladder` from them; the one
/// place where both a study and a merge of its shards get their result, so the two are identical.
/// tro_lap_time_s: per stack name.
nlohmann::json assembleStudy(nlohmann::json settings, nlohmann::json runs, const nlohmann::json& tro_lap_time_s,
                             nlohmann::json timing);

/// Merges shards (each a study.json with its file name for messages) into the unsharded result.
/// Shards of different studies (track, laps, seed, runs, mode, stacks, ranges), a shard given twice or
/// a missing shard -> InputError naming the file.
nlohmann::json mergeStudies(const std::vector<std::pair<std::string, nlohmann::json>>& shards);

/// The study's ranges as study.json writes them.
nlohmann::json rangesJson(const StudyConfig& config);

}  // namespace codrive::study
