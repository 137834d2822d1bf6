// The cone CSV of the Formula Student simulators: tag,x,y (further columns ignored).
#include "core/error.hpp"
#include "track/cone_map.hpp"

namespace codrive::track {
namespace {

bool isHeaderTag(std::string cell) {
  cell = trim(cell);
  if (cell.size() >= 2 && (cell.front() == '"' || cell.front() == '\'') && cell.back() == cell.front())
    cell = cell.substr(1, cell.size() - 2);
  return cell == "tag" || cell == "Tag" || cell == "TAG";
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
    const std::optional<ConeClass> cls = parseConeClass(cells[0]);
    if (first) {
      first = false;
      if (!cls && isHeaderTag(cells[0])) continue;
    }
    if (!cls)
      throw InputError(file.path, line,
                       "unknown cone tag '" + cells[0] + "' (expected " + coneClassList() + ")");
    if (cells.size() < 3)
      throw InputError(file.path, line,
                       "short row: expected tag,x,y, found " + std::to_string(cells.size()) +
                           " column(s)");
    Cone cone;
    cone.position.x() = parseNumber(cells[1], file.path, line, "x", kMaxCoordinate_m);
    cone.position.y() = parseNumber(cells[2], file.path, line, "y", kMaxCoordinate_m);
    cone.line = line;
    switch (*cls) {
      case ConeClass::kBlue: map.left.push_back(cone); break;
      case ConeClass::kYellow: map.right.push_back(cone); break;
      case ConeClass::kBigOrange: map.big_orange.push_back(cone); break;
      case ConeClass::kSmallOrange:
      case ConeClass::kUnknown: ++map.skipped[std::string(coneClassName(*cls)) + " (no side)"]; break;
      case ConeClass::kTimekeeping:
      case ConeClass::kInvisible: ++map.skipped[coneClassName(*cls)]; break;
    }
  }
  return map;
}

}  // namespace codrive::track
