// Cone YAML (fssim or PacSim layout): the reader, the centre line, then the path builder.
#include "fuzz_input.hpp"
#include "track/cone_centreline.hpp"
#include "track/cone_map.hpp"
#include "track/path_builder.hpp"
#include "track/text_input.hpp"
#include "track_check.hpp"

namespace {
void run(const std::string& path) {
  using namespace codrive::track;
  const TrackOptions options;
  const TextFile file = readTextFile(path);
  codrive::fuzz::checkAcceptedTrack(buildReferencePath(centreLineFromCones(readConeYaml(file), options), options));
}
}  // namespace

CODRIVE_FUZZ_FILE("cones.yaml", run)
