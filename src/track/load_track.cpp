// loadTrack / makeReferencePath: the entry points of the track layer.
#include "core/error.hpp"
#include "track/centreline_csv.hpp"
#include "track/cone_centreline.hpp"
#include "track/cone_map.hpp"
#include "track/path_builder.hpp"
#include "track/reference_path.hpp"
#include "track/track_format.hpp"

namespace codrive::track {

namespace {

/// The cone map a track file holds; nullopt for a centre line.
std::optional<ConeMap> coneMapOf(const TextFile& file) {
  switch (detectTrackFormat(file)) {
    case TrackFormat::kCentreLineCsv: return std::nullopt;
    case TrackFormat::kConeCsv: return readConeCsv(file);
    case TrackFormat::kConeYaml: return readConeYaml(file);
  }
  throw InputError(file.path, 0, "unsupported track format");
}

}  // namespace

TrackFile readTrackFile(const std::string& path) {
  TrackFile f;
  f.text = readTextFile(path);
  f.cones = coneMapOf(f.text);
  return f;
}

ReferencePath buildTrack(const TrackFile& file, const TrackOptions& options) {
  checkOptions(options);
  return file.cones ? buildReferencePath(centreLineFromCones(*file.cones, options), options)
                    : buildReferencePath(readCentreLineCsv(file.text), options);
}

ReferencePath loadTrack(const std::string& path, const TrackOptions& options, std::optional<ConeMap>* cones) {
  checkOptions(options);
  TrackFile file = readTrackFile(path);
  ReferencePath track = buildTrack(file, options);
  if (cones) *cones = std::move(file.cones);
  return track;
}

std::optional<ConeMap> readConeMapFile(const std::string& path) { return coneMapOf(readTextFile(path)); }

ReferencePath trackFromCones(const ConeMap& map, const TrackOptions& options) {
  checkOptions(options);
  return buildReferencePath(centreLineFromCones(map, options), options);
}

ReferencePath makeReferencePath(std::vector<Eigen::Vector2d> centre, std::vector<double> wl,
                                std::vector<double> wr, const std::string& name,
                                const TrackOptions& options) {
  RawTrack raw;
  raw.name = name;
  raw.centre = std::move(centre);
  raw.width_left_m = std::move(wl);
  raw.width_right_m = std::move(wr);
  return buildReferencePath(raw, options);
}

}  // namespace codrive::track
