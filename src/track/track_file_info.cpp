#include "track/track_file_info.hpp"

#include "track/centreline_csv.hpp"

namespace codrive::track {

TrackFileInfo inspectTrackFile(const std::string& path) {
  const TextFile file = readTextFile(path);
  TrackFileInfo info;
  info.path = path;
  info.format = detectTrackFormat(file);
  switch (info.format) {
    case TrackFormat::kCentreLineCsv: readCentreLineCsv(file); break;
    case TrackFormat::kConeCsv: info.skipped_cones = readConeCsv(file).skipped; break;
    case TrackFormat::kConeYaml: info.skipped_cones = readConeYaml(file).skipped; break;
  }
  return info;
}

const char* trackKind(TrackFormat format) {
  return format == TrackFormat::kCentreLineCsv ? "centre line" : "cones";
}

std::string skippedConesNote(const TrackFileInfo& info) {
  const std::string what = describeSkipped(info.skipped_cones);
  if (what.empty()) return "";
  return info.path + ": skipped " + what + " (they mark no boundary)";
}

}  // namespace codrive::track
