#include "track/track_file_info.hpp"

#include "track/centreline_csv.hpp"

namespace codrive::track {

TrackFileInfo inspectTrackFile(const std::string& path) {
  const TrackFile file = readTrackFile(path);
  if (!file.cones) readCentreLineCsv(file.text);  // a centre line is checked as well
  return inspectTrackFile(file);
}

TrackFileInfo inspectTrackFile(const TrackFile& file) {
  TrackFileInfo info;
  info.path = file.text.path;
  info.format = detectTrackFormat(file.text);
  if (file.cones) info.skipped_cones = file.cones->skipped;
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
