// codrive tracks: the bundled tracks, as --track takes them.
#include <cstdio>

#include "bundled_tracks.hpp"
#include "command.hpp"
#include "track/reference_path.hpp"
#include "track/track_file_info.hpp"

namespace codrive::app {

namespace {

int runTracks() {
  const std::vector<BundledTrack> tracks = bundledTracks();
  std::printf("%-22s %-12s %10s  %-66s %s\n", "name", "kind", "length", "source", "licence");
  for (const BundledTrack& t : tracks) {
    const track::TrackFileInfo info = track::inspectTrackFile(t.path);
    const track::ReferencePath path = track::loadTrack(t.path);  // the geometry as in the file, no margin
    std::printf("%-22s %-12s %8.1f m  %-66s %s\n", t.name.c_str(), track::trackKind(info.format), path.length(),
                t.source.empty() ? "-" : t.source.c_str(), t.licence.empty() ? "-" : t.licence.c_str());
  }
  std::printf("(--track NAME or file name; a name both a .csv and a .yaml have is the .yaml; files in %s)\n",
              dataPath("data/tracks").c_str());
  return 0;
}

}  // namespace

void addTracksCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("tracks", "list the bundled tracks (name for --track, kind, length, source, licence)");
  sub->callback([&action] { action = [] { return runTracks(); }; });
}

}  // namespace codrive::app
