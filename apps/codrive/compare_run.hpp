#pragma once
// `codrive compare`: TRO, the paper's full stack and its baseline on one track, and codrive's
// full stack, for the command line and the Python module alike.
#include <CLI/CLI.hpp>

#include <string>

#include <nlohmann/json.hpp>

#include "race_run.hpp"

namespace codrive::app {

struct CompareOptions {
  RunOptions run;
  std::string out;  ///< "": nothing written
};

/// The run's options and --out (optional here; the command line requires it).
void addCompareOptions(CLI::App* sub, CompareOptions& o);

struct Comparison {
  StackRun full, paper, baseline;
  nlohmann::json tro;      ///< tro/tro.json: the full stack's line
  nlohmann::json table;    ///< compare.json
};

/// The three runs; given out, every file and report.html as the command writes them (each run's
/// as it finishes).
Comparison compare(const CompareOptions& o);

}  // namespace codrive::app
