#include "bundled_tracks.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "data_paths.hpp"
#include "core/error.hpp"

namespace codrive::app {
namespace {

namespace fs = std::filesystem;

std::string trimmed(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string withoutBackticks(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '`'), s.end());
  return trimmed(s);
}

std::vector<std::string> tableCells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t begin = 1;
  for (std::size_t bar = line.find('|', begin); bar != std::string::npos; bar = line.find('|', begin)) {
    cells.push_back(trimmed(line.substr(begin, bar - begin)));
    begin = bar + 1;
  }
  return cells;
}

struct SourceRow {
  std::string pattern;  ///< a file name, or a prefix ending in '*'
  std::string source, licence;
};

/// The README's tables: | `file or prefix_*` | what | source | licence | (real tracks) and
/// | `file` | what | under a "Generated here" heading.
std::vector<SourceRow> readmeRows(const std::string& readme) {
  std::vector<SourceRow> rows;
  std::ifstream in(readme);
  std::string heading;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) heading = withoutBackticks(line.substr(3));
    if (line.rfind("| `", 0) != 0) continue;
    const std::vector<std::string> cells = tableCells(line);
    if (cells.size() < 2) continue;
    SourceRow row;
    row.pattern = withoutBackticks(cells[0]);
    if (cells.size() >= 4) {
      row.source = withoutBackticks(cells[2]);
      row.licence = withoutBackticks(cells[3]);
    } else {
      row.source = heading;
      row.licence = "-";
    }
    rows.push_back(row);
  }
  return rows;
}

bool matches(const std::string& pattern, const std::string& file) {
  if (!pattern.empty() && pattern.back() == '*') return file.rfind(pattern.substr(0, pattern.size() - 1), 0) == 0;
  return pattern == file;
}

std::string joinedNames(const std::vector<BundledTrack>& tracks) {
  std::string names;
  for (const BundledTrack& t : tracks) names += (names.empty() ? "" : ", ") + t.name;
  return names;
}

}  // namespace

std::vector<BundledTrack> bundledTracks() {
  const fs::path dir = dataPath("data/tracks");
  std::vector<BundledTrack> tracks;
  std::map<std::string, int> stems;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".csv" && ext != ".yaml")) continue;
    BundledTrack t;
    t.file = e.path().filename().string();
    t.path = e.path().string();
    tracks.push_back(t);
    ++stems[e.path().stem().string()];
  }
  const std::vector<SourceRow> rows = readmeRows((dir / "README.md").string());
  for (BundledTrack& t : tracks) {
    const std::string stem = fs::path(t.file).stem().string();
    // a stem both files share: the bare name is the simulator's own file (.yaml)
    t.name = stems[stem] > 1 && fs::path(t.file).extension() != ".yaml" ? t.file : stem;
    for (const SourceRow& row : rows) {
      if (!matches(row.pattern, t.file)) continue;
      t.source = row.source;
      t.licence = row.licence;
      break;
    }
  }
  std::sort(tracks.begin(), tracks.end(), [](const BundledTrack& a, const BundledTrack& b) { return a.name < b.name; });
  return tracks;
}

std::string resolveTrackArgument(const std::string& arg) {
  if (arg.empty()) return defaultTrackPath();
  std::error_code ec;
  if (fs::exists(arg, ec) || arg.find('/') != std::string::npos) return arg;
  const std::vector<BundledTrack> tracks = bundledTracks();
  for (const BundledTrack& t : tracks)
    if (t.name == arg || t.file == arg) return t.path;
  throw InputError(arg, 0, "no such file, nor a bundled track (codrive tracks lists them: " + joinedNames(tracks) + ")");
}

}  // namespace codrive::app
