#include "loop/world.hpp"

namespace codrive::sim {

World loadWorld(const std::string& track_file) {
  World w;
  track::TrackOptions exact;
  exact.safety_margin_m = 0.0;
  std::optional<track::ConeMap> map;
  w.track = std::make_shared<const track::ReferencePath>(track::loadTrack(track_file, exact, &map));
  w.name = w.track->name();
  w.cones = std::make_shared<const track::ConeIndex>(map ? track::worldCones(*map) : std::vector<track::WorldCone>{});
  return w;
}

}  // namespace codrive::sim
