#pragma once
// Each sub-command lives in its own file and registers itself on the root CLI11 app.
// The callback it stores returns the process exit status (0 ok, 2 bad input, 3 failed run).
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "report/html_report.hpp"

namespace codrive::app {

using Action = std::function<int()>;

/// Paths of the bundled default data (resolved relative to the source tree at build time,
/// overridable with the CODRIVE_DATA_DIR environment variable).
std::string dataPath(const std::string& relative);
std::string defaultTrackPath();
std::string defaultVehiclePath();
/// The report's page template (data/report) and Chart.js (CODRIVE_CHARTJS overrides the path
/// configured at build time, by default Debian's libjs-chart.js).
report::ReportAssets reportAssets();

void addOptimizeCommand(CLI::App& root, Action& action);
void addSimulateCommand(CLI::App& root, Action& action);
void addManeuverCommand(CLI::App& root, Action& action);
void addCompareCommand(CLI::App& root, Action& action);
void addReportCommand(CLI::App& root, Action& action);
void addIdentifyCommand(CLI::App& root, Action& action);
void addStudyCommand(CLI::App& root, Action& action);
void addTracksCommand(CLI::App& root, Action& action);

}  // namespace codrive::app
