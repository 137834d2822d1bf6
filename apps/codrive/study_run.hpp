#pragma once
// `codrive study`: a Monte Carlo study of the stacks on perturbed plants (study.json), for the
// command line and the Python module alike.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "study/study.hpp"
#include "run_config.hpp"
#include "track_options.hpp"
#include "tro_options.hpp"

namespace codrive::app {

struct StudyRunOptions : RunFileOptions {
  int runs = 0, laps = 0;  ///< required (0: not given)
  std::string stack = "all";
  bool ablate = false;
  std::uint64_t seed = 1;
  std::string mode = "random";
  int jobs = 0;  ///< 0: the number of cores
  std::string shard = "1/1";
  std::string noise = "on";
  bool keep_runs = false;
  std::string config_file;  ///< the perturbation ranges ("": config/study.yaml)
  std::string out;  ///< "": nothing written
};

/// The study's options, --out among them (optional here; the command line requires it).
void addStudyOptions(CLI::App* sub, StudyRunOptions& o);

/// Checks the options (bad input -> InputError before anything runs), says on stderr what it
/// studies, runs the study (progress: after each run) and returns study.json; given out, writes
/// it there (and with keep_runs each run's summary.json and log.csv under out/runs/).
nlohmann::json runStudyFrom(const StudyRunOptions& o, const study::StudyProgress& progress = {});

/// DIR/study.json (DIR created if missing).
void writeStudy(const nlohmann::json& study, const std::string& dir);

}  // namespace codrive::app
