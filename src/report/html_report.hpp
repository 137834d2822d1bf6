#pragma once
// `codrive report DIR`: one self-contained HTML page of figures drawn with Chart.js (the Debian
// package libjs-chart.js), the library, the figures' code and the data inline, so the page opens
// offline and can be mailed as one file.
#include <string>

namespace codrive::report {

/// Where the page's parts are found.
struct ReportAssets {
  std::string template_dir;  ///< report.html and report.js (data/report of the sources)
  std::string library_js;    ///< Chart.js's browser bundle (chart.min.js)
};

/// Writes DIR/report.html and returns its path. InputError when DIR holds no codrive outputs, one
/// of its files is bad or truncated, or an asset is missing (naming it and how to install it).
std::string writeReport(const std::string& dir, const ReportAssets& assets);

}  // namespace codrive::report
