#pragma once
// The report's reader of codrive's CSV outputs (log.csv, raceline.csv, track.csv, ...): a header
// line, then rows of exactly as many cells. Strict, since a run killed mid-write leaves a
// truncated file that must not be drawn as if it were whole.
#include <cstddef>
#include <string>
#include <vector>

namespace codrive::report {

class CsvTable {
 public:
  const std::string& path() const { return path_; }
  std::size_t rows() const { return rows_; }
  bool has(const std::string& name) const;
  /// A numeric column; InputError(path, 1, ...) when the header lacks it.
  const std::vector<double>& column(const std::string& name) const;
  /// A text column (one named in readCsvTable's text_columns).
  const std::vector<std::string>& text(const std::string& name) const;

 private:
  friend CsvTable readCsvTable(const std::string&, const std::vector<std::string>&, const std::vector<std::string>&);
  int index(const std::string& name) const;
  std::string path_;
  std::size_t rows_ = 0;
  std::vector<std::string> names_;
  std::vector<bool> is_text_;
  std::vector<std::vector<double>> numbers_;     // by header position (empty for text columns)
  std::vector<std::vector<std::string>> texts_;  // by header position (empty for numeric ones)
};

/// Reads `path`. Every cell is a number (nan and inf allowed: a diverged run's log is data)
/// except in text_columns. InputError(path, line, what) when the file is missing, a required
/// column is absent, a row has too few or too many cells, a cell is not a number, or the last
/// line has no line end (a truncated write).
CsvTable readCsvTable(const std::string& path, const std::vector<std::string>& required,
                      const std::vector<std::string>& text_columns = {});

}  // namespace codrive::report
