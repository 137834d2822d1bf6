#include <algorithm>
#include <cctype>

#include "core/error.hpp"
#include "track/cone_map.hpp"

namespace codrive::track {
namespace {

std::string lowerUnquoted(std::string s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
    s = s.substr(1, s.size() - 2);
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

ConeMap readConeCsv(const TextFile& file) {
  ConeMap map;
  map.file = file.path;
  bool first = true;
  for (std::size_t k = 0; k < file.lines.size(); ++k) {
    const int line = static_cast<int>(k) + 1;
    const std::string text = trim(file.lines[k]);
    if (text.empty() || text[0] == '#') continue;
    const auto cells = splitCells(text);
    const std::string tag = lowerUnquoted(cells[0]);
    if (first) {
      first = false;
      if (tag == "tag") continue;  // header
    }
    if (cells.size() < 3)
      throw InputError(file.path, line,
                       "short row: expected tag,x,y, found " + std::to_string(cells.size()) +
                           " column(s)");
    Cone cone;
    cone.position.x() = parseNumber(cells[1], file.path, line, "x", kMaxCoordinate_m);
    cone.position.y() = parseNumber(cells[2], file.path, line, "y", kMaxCoordinate_m);
    cone.line = line;
    if (tag == "blue") map.left.push_back(cone);
    else if (tag == "yellow") map.right.push_back(cone);
    else if (tag == "orange") map.orange.push_back(cone);
    else if (tag == "big_orange") map.big_orange.push_back(cone);
    else
      throw InputError(file.path, line,
                       "unknown cone tag '" + cells[0] +
                           "' (expected blue, yellow, orange or big_orange)");
  }
  return map;
}

}  // namespace codrive::track
