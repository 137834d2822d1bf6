#pragma once
// Command-line options of the TRO, shared by optimize, simulate, compare and study: its tuning
// file and a choice of solver that overrides the file's.
#include <CLI/CLI.hpp>

#include <string>

#include "planning/tro_settings.hpp"

namespace codrive::app {

struct TroOptions {
  std::string file;    ///< "" = config/tro.yaml
  std::string solver;  ///< "" = the file's solver.name
};

void addTroOptions(CLI::App* sub, TroOptions& o);
std::string troConfigPath(const TroOptions& o);
/// The TRO file's settings with --solver applied (bad input -> InputError).
planning::TroSettings loadTro(const TroOptions& o);

}  // namespace codrive::app
