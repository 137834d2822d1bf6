#include "report/downsample.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::report {

std::vector<std::size_t> everyDistance(const std::vector<double>& s, std::size_t begin, std::size_t end, double step) {
  std::vector<std::size_t> rows;
  if (begin >= end) return rows;
  rows.push_back(begin);
  for (std::size_t i = begin + 1; i + 1 < end; ++i)
    if (s[i] - s[rows.back()] >= step) rows.push_back(i);
  if (end - 1 > begin) rows.push_back(end - 1);
  return rows;
}

std::vector<std::size_t> everyNth(std::size_t begin, std::size_t end, std::size_t min_stride, std::size_t max_rows) {
  std::vector<std::size_t> rows;
  if (begin >= end) return rows;
  const std::size_t n = end - begin;
  const std::size_t stride = std::max({min_stride, std::size_t{1}, (n + max_rows - 1) / std::max<std::size_t>(max_rows, 1)});
  rows.reserve(n / stride + 1);
  for (std::size_t i = begin; i < end; i += stride) rows.push_back(i);
  return rows;
}

double rounded(double value, int decimals) {
  const double f = std::pow(10.0, decimals);
  return std::round(value * f) / f;
}

nlohmann::json pick(const std::vector<double>& column, const std::vector<std::size_t>& rows, int decimals, double scale) {
  nlohmann::json out = nlohmann::json::array();
  out.get_ref<nlohmann::json::array_t&>().reserve(rows.size());
  for (std::size_t i : rows) {
    const double v = column[i] * scale;
    if (std::isfinite(v))
      out.push_back(rounded(v, decimals));
    else
      out.push_back(nullptr);
  }
  return out;
}

nlohmann::json pickMean(const std::vector<double>& column, const std::vector<std::size_t>& rows, std::size_t end,
                        int decimals, double scale) {
  nlohmann::json out = nlohmann::json::array();
  out.get_ref<nlohmann::json::array_t&>().reserve(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t to = k + 1 < rows.size() ? rows[k + 1] : std::max(end, rows[k] + 1);
    double sum = 0.0;
    for (std::size_t i = rows[k]; i < to; ++i) sum += column[i];
    const double v = scale * sum / static_cast<double>(to - rows[k]);
    if (std::isfinite(v))
      out.push_back(rounded(v, decimals));
    else
      out.push_back(nullptr);
  }
  return out;
}

}  // namespace codrive::report
