#pragma once
// Each sub-command lives in its own file and registers itself on the root CLI11 app.
// The callback it stores returns the process exit status (0 ok, 2 bad input, 3 failed run).
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "data_paths.hpp"

namespace codrive::app {

using Action = std::function<int()>;

void addOptimizeCommand(CLI::App& root, Action& action);
void addSimulateCommand(CLI::App& root, Action& action);
void addManeuverCommand(CLI::App& root, Action& action);
void addCompareCommand(CLI::App& root, Action& action);
void addReportCommand(CLI::App& root, Action& action);
void addIdentifyCommand(CLI::App& root, Action& action);
void addStudyCommand(CLI::App& root, Action& action);
void addTracksCommand(CLI::App& root, Action& action);
void addDriveCommand(CLI::App& root, Action& action);
void addPlantCommand(CLI::App& root, Action& action);
void addMissionCommand(CLI::App& root, Action& action);

}  // namespace codrive::app
