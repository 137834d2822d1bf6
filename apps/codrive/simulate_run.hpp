#pragma once
// `codrive simulate`: one stack driving laps in closed loop, for the command line and the Python
// module alike.
#include <CLI/CLI.hpp>

#include <string>

#include "race_run.hpp"

namespace codrive::app {

struct SimulateOptions {
  RunOptions run;
  std::string stack = "full";
  sim::PlantKind plant = sim::PlantKind::kCar;
  std::string out;  ///< "": nothing written
};

/// The run's options, --stack, --plant and --out (optional here; the command line requires it).
void addSimulateOptions(CLI::App* sub, SimulateOptions& o);

/// TRO, then the run; given out, its files and report.html as the command writes them.
StackRun simulate(const SimulateOptions& o);

}  // namespace codrive::app
