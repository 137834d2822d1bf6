// codrive tracks: the bundled tracks, as --track takes them.
#include <cstdio>

#include "bundled_tracks.hpp"
#include "command.hpp"
#include "core/error.hpp"
#include "track/reference_path.hpp"
#include "track/track_file_info.hpp"

namespace codrive::app {

namespace {

int runTracks() {
  const std::vector<BundledTrack> tracks = bundledTracks();
  std::vector<std::string> refused;
  std::printf("%-26s %-12s %10s  %-70s %s\n", "name", "kind", "length", "source", "licence");
  for (const BundledTrack& t : tracks) {
    const track::TrackFile file = track::readTrackFile(t.path);
    const track::TrackFileInfo info = track::inspectTrackFile(file);
    std::string length = "-";
    try {
      char text[32];
      // the geometry as in the file, no margin
      std::snprintf(text, sizeof text, "%8.1f m", track::buildTrack(file, track::TrackOptions{}).length());
      length = text;
    } catch (const InputError& e) {  // a file that is no lap (an acceleration run, a skidpad): listed, said why
      refused.push_back(t.name + ": " + e.message());
    }
    std::printf("%-26s %-12s %10s  %-70s %s\n", t.name.c_str(), track::trackKind(info.format), length.c_str(),
                t.source.empty() ? "-" : t.source.c_str(), t.licence.empty() ? "-" : t.licence.c_str());
  }
  std::printf("(--track NAME or file name; a name both a .csv and a .yaml have is the .yaml; files in %s)\n",
              dataPath("data/tracks").c_str());
  if (!refused.empty()) std::printf("not laps, --track refuses them:\n");
  for (const std::string& why : refused) std::printf("  %s\n", why.c_str());
  return 0;
}

}  // namespace

void addTracksCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("tracks", "list the bundled tracks (name for --track, kind, length, source, licence)");
  sub->callback([&action] { action = [] { return runTracks(); }; });
}

}  // namespace codrive::app
