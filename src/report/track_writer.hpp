#pragma once
// The track's geometry beside a run's outputs, for the report's maps: track.csv (centre line and
// the real edges) and, for a cone map, cones.csv.
#include <optional>
#include <string>

#include "track/reference_path.hpp"

namespace codrive::report {

/// `s_m,x_m,y_m,left_x_m,left_y_m,right_x_m,right_y_m` about every metre, the last row closing
/// the loop at s = length. The margin the path was built with is added back to its widths (the real edges).
void writeTrackCsv(const track::ReferencePath& track, const std::string& path);
/// `tag,x_m,y_m` of a cone map as read: blue the left boundary, yellow the right, big_orange the
/// start.
void writeConesCsv(const track::ConeMap& cones, const std::string& path);
/// Both into dir (cones.csv only for a cone map; an old one is removed).
void writeTrackFiles(const track::ReferencePath& track, const std::optional<track::ConeMap>& cones,
                     const std::string& dir);

}  // namespace codrive::report
