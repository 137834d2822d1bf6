#pragma once
// Where the commands find the bundled data (default track and car, config/, data/tracks/) and
// the report's assets.
#include <string>

#include "report/html_report.hpp"

namespace codrive::app {

/// Paths of the bundled default data: under the directory the CODRIVE_DATA_DIR environment variable
/// names, else the installed copy (PREFIX/share/codrive) for an installed codrive, else the source
/// tree it was built from.
std::string dataPath(const std::string& relative);
std::string defaultTrackPath();
std::string defaultVehiclePath();
/// The report's page template (data/report) and Chart.js (CODRIVE_CHARTJS overrides the path
/// configured at build time, by default Debian's libjs-chart.js).
report::ReportAssets reportAssets();

}  // namespace codrive::app
