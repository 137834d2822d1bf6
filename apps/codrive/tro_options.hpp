#pragma once
// Command-line options of the TRO, shared by optimize, simulate, compare and study: its tuning
// file and a choice of solver that overrides the file's.
#include <CLI/CLI.hpp>

#include <string>

#include <nlohmann/json.hpp>

#include "planning/tro_settings.hpp"

namespace codrive::app {

struct TroOptions {
  std::string file;    ///< "" = config/tro.yaml
  std::string solver;  ///< "" = the file's solver.name
};

void addTroOptions(CLI::App* sub, TroOptions& o);
std::string troConfigPath(const TroOptions& o);
/// The TRO file read once: its settings with --solver applied, and its values as written (the
/// echo in tro.json and summary.json). Bad input -> InputError.
struct TroFile {
  planning::TroSettings settings;
  nlohmann::json values;
};
TroFile loadTroFile(const TroOptions& o);

}  // namespace codrive::app
