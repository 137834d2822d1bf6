#pragma once
// The track's geometry beside a run's outputs, for the report's maps: track.csv (centre line and
// the real edges) and, for a cone map, cones.csv.
#include <string>

#include "track/reference_path.hpp"

namespace codrive::report {

/// `s_m,x_m,y_m,left_x_m,left_y_m,right_x_m,right_y_m` about every metre, the last row closing
/// the loop at s = length. The margin the path was built with is added back to its widths (the real edges).
void writeTrackCsv(const track::ReferencePath& track, const std::string& path);
/// `tag,x_m,y_m` of the cones when track_file is a cone map (CSV or YAML): blue the left
/// boundary, yellow the right, big_orange the start; returns false (and writes nothing) for a
/// centre-line file.
bool writeConesCsv(const std::string& track_file, const std::string& path);
/// Both, into dir.
void writeTrackFiles(const track::ReferencePath& track, const std::string& track_file, const std::string& dir);

}  // namespace codrive::report
