#include "report/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "core/error.hpp"

namespace codrive::report {

namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The cells of one line (a trailing '\r' dropped) into cells.
void splitLine(std::string_view line, std::vector<std::string_view>& cells) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  cells.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

bool parseNumber(std::string_view cell, double& value) {
  while (!cell.empty() && cell.front() == ' ') cell.remove_prefix(1);
  while (!cell.empty() && cell.back() == ' ') cell.remove_suffix(1);
  if (cell.empty()) return false;
  if (cell.front() == '+') cell.remove_prefix(1);
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  return ec == std::errc() && end == cell.data() + cell.size();
}

}  // namespace

int CsvTable::index(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
}

bool CsvTable::has(const std::string& name) const { return index(name) >= 0; }

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const int i = index(name);
  if (i < 0 || is_text_[i]) throw InputError(path_, 1, "no numeric column '" + name + "' in the header");
  return numbers_[i];
}

const std::vector<std::string>& CsvTable::text(const std::string& name) const {
  const int i = index(name);
  if (i < 0 || !is_text_[i]) throw InputError(path_, 1, "no text column '" + name + "' in the header");
  return texts_[i];
}

CsvTable readCsvTable(const std::string& path, const std::vector<std::string>& required,
                      const std::vector<std::string>& text_columns) {
  const std::string text = readAll(path);
  CsvTable t;
  t.path_ = path;
  if (text.empty()) throw InputError(path, 1, "empty file (no header line)");
  if (text.back() != '\n') {
    const int last_line = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    throw InputError(path, last_line, "truncated: the last line has no line end (the file was cut off while written)");
  }
  std::vector<std::string_view> cells;
  std::size_t pos = text.find('\n');
  splitLine(std::string_view(text).substr(0, pos), cells);
  for (std::string_view c : cells) t.names_.emplace_back(c);
  for (const std::string& r : required)
    if (!t.has(r)) throw InputError(path, 1, "the header has no column '" + r + "'");
  const std::size_t n = t.names_.size();
  t.is_text_.resize(n);
  t.numbers_.resize(n);
  t.texts_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    t.is_text_[i] = std::find(text_columns.begin(), text_columns.end(), t.names_[i]) != text_columns.end();
  const std::size_t rows_guess = std::count(text.begin(), text.end(), '\n');
  for (std::size_t i = 0; i < n; ++i)
    if (!t.is_text_[i]) t.numbers_[i].reserve(rows_guess);
  int line = 1;
  for (std::size_t begin = pos + 1; begin < text.size(); begin = pos + 1) {
    ++line;
    pos = text.find('\n', begin);
    const std::string_view row = std::string_view(text).substr(begin, pos - begin);
    if (row.empty() || row == "\r") throw InputError(path, line, "empty line");
    splitLine(row, cells);
    if (cells.size() != n)
      throw InputError(path, line,
                       (cells.size() < n ? "truncated row: " : "too many cells: ") + std::to_string(cells.size()) +
                           " cells where the header has " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) {
      if (t.is_text_[i]) {
        t.texts_[i].emplace_back(cells[i]);
        continue;
      }
      double v = 0.0;
      if (!parseNumber(cells[i], v))
        throw InputError(path, line, "column '" + t.names_[i] + "': not a number: '" + std::string(cells[i]) + "'");
      t.numbers_[i].push_back(v);
    }
    ++t.rows_;
  }
  return t;
}

}  // namespace codrive::report
