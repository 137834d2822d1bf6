// Centre-line CSV: text checks, the reader, then the path builder on what it accepts.
#include "fuzz_input.hpp"
#include "track/centreline_csv.hpp"
#include "track/path_builder.hpp"
#include "track/text_input.hpp"
#include "track_check.hpp"

namespace {
void run(const std::string& path) {
  using namespace codrive::track;
  const TextFile file = readTextFile(path);
  codrive::fuzz::checkAcceptedTrack(buildReferencePath(readCentreLineCsv(file), TrackOptions{}));
}
}  // namespace

CODRIVE_FUZZ_FILE("track.csv", run)
