#include "track/text_input.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace codrive::track {
namespace {

/// Length of the UTF-8 sequence starting at s[i], 0 if invalid.
std::size_t utf8Length(const std::string& s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t len = 0;
  if (c >= 0xC2 && c <= 0xDF) len = 2;
  else if (c >= 0xE0 && c <= 0xEF) len = 3;
  else if (c >= 0xF0 && c <= 0xF4) len = 4;
  else return 0;
  if (i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  return len;
}

}  // namespace

TextFile readTextFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, 0, "file not found");
  if (fs::is_directory(st)) throw InputError(path, 0, "is a directory, expected a track file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  TextFile file;
  file.path = path;
  file.content = buffer.str();
  if (in.bad()) throw InputError(path, 0, "cannot read file");

  std::size_t start = 0;
  if (file.content.compare(0, 3, "\xEF\xBB\xBF") == 0) start = 3;  // UTF-8 byte order mark
  int line = 1;
  for (std::size_t i = start; i < file.content.size(); ++i) {
    const auto c = static_cast<unsigned char>(file.content[i]);
    if (c == '\n') {
      ++line;
    } else if (c >= 0x80) {
      const std::size_t len = utf8Length(file.content, i);
      if (len == 0) throw InputError(path, line, "binary content (invalid UTF-8), not a track file");
      i += len - 1;
    } else if ((c < 0x20 && c != '\t' && c != '\r' && c != '\f' && c != '\v') || c == 0x7F) {
      throw InputError(path, line, "binary content (control byte), not a track file");
    }
  }
  std::string line_text;
  std::istringstream lines(file.content.substr(start));
  while (std::getline(lines, line_text)) {
    if (!line_text.empty() && line_text.back() == '\r') line_text.pop_back();
    file.lines.push_back(line_text);
  }
  bool blank = true;
  for (const auto& l : file.lines) blank = blank && isBlank(l);
  if (blank) throw InputError(path, 0, "empty file");
  return file;
}

std::string fileStem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

std::string trim(const std::string& s) {
  const char* ws = " \t\r\f\v\n";
  const std::size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return {};
  const std::size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCells(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = line.find(separator, begin);
    cells.push_back(trim(line.substr(begin, end == std::string::npos ? std::string::npos : end - begin)));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return cells;
}

bool isBlank(const std::string& line) { return trim(line).empty(); }

bool looksNumeric(const std::string& cell) {
  const std::string t = trim(cell);
  if (t.empty()) return false;
  char* end = nullptr;
  std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

double parseNumber(const std::string& cell, const std::string& file, int line,
                   const std::string& column, double max_abs) {
  const std::string t = trim(cell);
  if (t.empty()) throw InputError(file, line, "empty " + column + " cell");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size())
    throw InputError(file, line, column + " is not a number: '" + t + "'");
  if (!std::isfinite(v) || errno == ERANGE)
    throw InputError(file, line, column + " is not finite: '" + t + "'");
  if (std::abs(v) > max_abs) {
    std::ostringstream msg;
    msg << column << " = " << t << " is absurd (|value| > " << max_abs << ")";
    throw InputError(file, line, msg.str());
  }
  return v;
}

}  // namespace codrive::track
