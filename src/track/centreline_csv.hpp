#pragma once
// The centre-line CSV of the public racetrack databases: header
// `# x_m,y_m,w_tr_right_m,w_tr_left_m`, one point a line, closed loop, either direction.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "track/path_builder.hpp"
#include "track/text_input.hpp"

namespace codrive::track {

RawTrack readCentreLineCsv(const TextFile& file);

/// Writes samples in the centre-line CSV format (InputError if the file cannot be written).
void writeCentreLineCsv(const std::string& path, const std::vector<Eigen::Vector2d>& centre,
                        const std::vector<double>& width_left_m,
                        const std::vector<double>& width_right_m);
/// Writes a path sampled about every spacing_m metres from s = 0.
void writeCentreLineCsv(const std::string& path, const ReferencePath& reference,
                        double spacing_m = 1.0);

}  // namespace codrive::track
