#pragma once
// `codrive report DIR`: the paper's figures from the outputs of optimize / simulate / compare
// (speed along the track, lap times, g-g diagram, driven lines) as SVG files and one HTML page.
#include <string>

namespace codrive::report {

/// Writes DIR/report.html and DIR/fig_*.svg; returns the path of the page. InputError when DIR
/// holds no outputs of codrive.
std::string writeReport(const std::string& dir);

}  // namespace codrive::report
