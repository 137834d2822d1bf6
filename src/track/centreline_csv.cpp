#include "track/centreline_csv.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>

#include "core/error.hpp"

namespace codrive::track {
namespace {

constexpr std::array<const char*, 4> kColumns = {"x_m", "y_m", "w_tr_right_m", "w_tr_left_m"};

/// Column index of each of kColumns; the standard order when the file has no header.
std::array<std::size_t, 4> headerColumns(const std::vector<std::string>& names,
                                         const std::string& file, int line,
                                         std::size_t& column_count) {
  std::array<std::size_t, 4> index{};
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    std::size_t found = names.size();
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] != kColumns[c]) continue;
      if (found != names.size())
        throw InputError(file, line, std::string("duplicate column ") + kColumns[c]);
      found = k;
    }
    if (found == names.size())
      throw InputError(file, line,
                       std::string("header lacks column ") + kColumns[c] +
                           " (expected # x_m,y_m,w_tr_right_m,w_tr_left_m)");
    index[c] = found;
  }
  column_count = names.size();
  return index;
}

}  // namespace

RawTrack readCentreLineCsv(const TextFile& file) {
  RawTrack raw;
  raw.file = file.path;
  raw.name = fileStem(file.path);
  std::array<std::size_t, 4> column{0, 1, 2, 3};
  std::size_t column_count = 4;
  bool first = true;
  for (std::size_t k = 0; k < file.lines.size(); ++k) {
    const int line = static_cast<int>(k) + 1;
    const std::string text = trim(file.lines[k]);
    if (text.empty()) continue;
    if (first) {
      first = false;
      if (text[0] == '#') {
        column = headerColumns(splitCells(text.substr(1)), file.path, line, column_count);
        continue;
      }
      const auto cells = splitCells(text);
      if (!looksNumeric(cells[0])) {
        column = headerColumns(cells, file.path, line, column_count);
        continue;
      }
    }
    if (text[0] == '#') continue;  // comment
    const auto cells = splitCells(text);
    if (cells.size() != column_count)
      throw InputError(file.path, line,
                       std::string(cells.size() < column_count ? "short row" : "long row") +
                           ": expected " + std::to_string(column_count) + " columns, found " +
                           std::to_string(cells.size()));
    const double x = parseNumber(cells[column[0]], file.path, line, "x_m", kMaxCoordinate_m);
    const double y = parseNumber(cells[column[1]], file.path, line, "y_m", kMaxCoordinate_m);
    const double wr = parseNumber(cells[column[2]], file.path, line, "w_tr_right_m", kMaxWidth_m);
    const double wl = parseNumber(cells[column[3]], file.path, line, "w_tr_left_m", kMaxWidth_m);
    if (!(wr > 0.0)) throw InputError(file.path, line, "non-positive width w_tr_right_m = " + cells[column[2]]);
    if (!(wl > 0.0)) throw InputError(file.path, line, "non-positive width w_tr_left_m = " + cells[column[3]]);
    raw.centre.emplace_back(x, y);
    raw.width_left_m.push_back(wl);
    raw.width_right_m.push_back(wr);
    raw.line.push_back(line);
  }
  return raw;
}

void writeCentreLineCsv(const std::string& path, const std::vector<Eigen::Vector2d>& centre,
                        const std::vector<double>& width_left_m,
                        const std::vector<double>& width_right_m) {
  if (width_left_m.size() != centre.size() || width_right_m.size() != centre.size())
    throw InputError(path, 0, "centre line and widths differ in length");
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, "cannot write file");
  out << "# x_m,y_m,w_tr_right_m,w_tr_left_m\n" << std::fixed << std::setprecision(6);
  for (std::size_t i = 0; i < centre.size(); ++i)
    out << centre[i].x() << ',' << centre[i].y() << ',' << width_right_m[i] << ','
        << width_left_m[i] << '\n';
  if (!out) throw InputError(path, 0, "cannot write file");
}

void writeCentreLineCsv(const std::string& path, const ReferencePath& reference,
                        double spacing_m) {
  if (!(spacing_m > 0.0)) throw InputError(path, 0, "spacing must be positive");
  const auto count = static_cast<std::size_t>(std::max(4.0, std::round(reference.length() / spacing_m)));
  std::vector<Eigen::Vector2d> centre(count);
  std::vector<double> wl(count), wr(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double s = reference.length() * static_cast<double>(i) / static_cast<double>(count);
    centre[i] = reference.position(s);
    wl[i] = reference.widthLeft(s);
    wr[i] = reference.widthRight(s);
  }
  writeCentreLineCsv(path, centre, wl, wr);
}

}  // namespace codrive::track
