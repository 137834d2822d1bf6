#pragma once
// Thinning a run's 200 Hz log for the page: by distance along the track for the figures over s
// and the maps, by time for clouds and the replay, rounded to the digits a figure can show.
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace codrive::report {

/// Rows of [begin, end) at least step apart in s (which increases along the rows), with the
/// first and the last row.
std::vector<std::size_t> everyDistance(const std::vector<double>& s, std::size_t begin, std::size_t end, double step);
/// Every k-th row of [begin, end), k >= min_stride and large enough that at most max_rows remain.
std::vector<std::size_t> everyNth(std::size_t begin, std::size_t end, std::size_t min_stride, std::size_t max_rows);
/// The values of column at the rows, times scale, rounded to `decimals` places (NaN and inf:
/// null, a gap in the figure).
nlohmann::json pick(const std::vector<double>& column, const std::vector<std::size_t>& rows, int decimals,
                    double scale = 1.0);
/// Like pick, but each value the mean of the rows from its row up to the next kept row (the last
/// up to end): a thinned trace of a noisy signal that keeps its level instead of aliasing.
nlohmann::json pickMean(const std::vector<double>& column, const std::vector<std::size_t>& rows, std::size_t end,
                        int decimals, double scale = 1.0);
/// One value rounded to `decimals` places.
double rounded(double value, int decimals);

}  // namespace codrive::report
