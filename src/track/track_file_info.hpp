#pragma once
// What a track file holds, without building its centre line: its format and the cones it has
// that bound nothing (for the command line's one-line account of them).
#include <string>

#include "track/cone_map.hpp"
#include "track/reference_path.hpp"
#include "track/track_format.hpp"

namespace codrive::track {

struct TrackFileInfo {
  std::string path;
  TrackFormat format = TrackFormat::kCentreLineCsv;
  SkippedCones skipped_cones;  ///< empty for a centre line
};

/// Reads and parses the file (bad input -> InputError as loadTrack).
TrackFileInfo inspectTrackFile(const std::string& path);
/// The same of a file already read.
TrackFileInfo inspectTrackFile(const TrackFile& file);

/// "cones" or "centre line".
const char* trackKind(TrackFormat format);

/// "FILE: skipped N class, ... (they mark no boundary)", "" when nothing was skipped.
std::string skippedConesNote(const TrackFileInfo& info);

}  // namespace codrive::track
