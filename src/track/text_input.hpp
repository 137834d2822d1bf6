#pragma once
// Reading track files as text: refuses what is not a readable text file and parses cells
// strictly, with errors naming the file and line.
#include <string>
#include <vector>

namespace codrive::track {

/// Whole file as text with its lines. Missing file, directory, empty file (only whitespace) or
/// binary content (NUL / control bytes, invalid UTF-8) -> InputError.
struct TextFile {
  std::string path;
  std::string content;
  std::vector<std::string> lines;  ///< without line terminators; line k is lines[k - 1]
};
TextFile readTextFile(const std::string& path);

/// File name without directory and last extension ("a/b/fsg2019_cones.csv" -> "fsg2019_cones").
std::string fileStem(const std::string& path);

std::string trim(const std::string& s);
std::vector<std::string> splitCells(const std::string& line, char separator = ',');
bool isBlank(const std::string& line);

/// True when the cell (trimmed) is a complete decimal number (may be nan / inf).
bool looksNumeric(const std::string& cell);

/// Parses a finite number with |value| <= max_abs; InputError(file, line, ...) otherwise,
/// naming the column.
double parseNumber(const std::string& cell, const std::string& file, int line,
                   const std::string& column, double max_abs);

/// Absurd magnitudes: no coordinate of a real track is this far from its origin [m].
inline constexpr double kMaxCoordinate_m = 1e6;
/// No track is wider than this to one side [m].
inline constexpr double kMaxWidth_m = 1e3;
/// No lap is longer than this [m] (the longest circuits are about 25 km): a few points far
/// apart would otherwise make a lap of 1e6 m that takes minutes to build at 0.5 m spacing.
inline constexpr double kMaxLapLength_m = 1e5;

}  // namespace codrive::track
