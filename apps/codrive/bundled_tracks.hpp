#pragma once
// The tracks shipped in data/tracks/ (found through dataPath, like the default track and car):
// their names for --track and what data/tracks/README.md says of their source and licence.
#include <string>
#include <vector>

namespace codrive::app {

struct BundledTrack {
  /// what --track takes: the file name without extension; where a .csv and a .yaml share it, the
  /// .yaml (the simulator's own file) has the bare name and the .csv its file name
  std::string name;
  std::string file;  ///< file name in data/tracks/
  std::string path;
  std::string source;   ///< from data/tracks/README.md ("" when it says nothing)
  std::string licence;
};

/// Every track file of data/tracks/ (.csv, .yaml), sorted by name.
std::vector<BundledTrack> bundledTracks();

/// What --track ARG means: "" -> the default track; an existing path -> itself; a bundled
/// track's name or file name -> its path (a shared stem means the .yaml, the simulator's own
/// file); ARG with a '/' -> itself (the reader reports a missing file). Anything else is an
/// InputError listing the names.
std::string resolveTrackArgument(const std::string& arg);

}  // namespace codrive::app
