#pragma once
// codrive plant serve: the four-wheel car and its estimator on the wall clock, talking DDS to
// the car's computer (codrive drive) as a team's simulator would.
#include <CLI/CLI.hpp>

#include <string>

#include "car_process.hpp"
#include "race_run.hpp"

namespace codrive::app {

struct PlantServeOptions {
  RunOptions run;
  CarProcessOptions process;
  double command_timeout_s = 0.1;
  double estimate_delay_s = 0.0, estimate_delay_from_s = 0.0;
  std::string out;
};

void addPlantServeOptions(CLI::App* sub, PlantServeOptions& o);
/// Serves until the laps are done and the car stands (or its failsafe stopped it); writes
/// DIR/summary.json and log.csv. Returns the summary.
sim::RunSummary servePlant(const PlantServeOptions& o);

}  // namespace codrive::app
