#include "loop/world.hpp"

namespace codrive::sim {

World worldOf(const track::TrackFile& file) {
  World w;
  track::TrackOptions exact;
  exact.safety_margin_m = 0.0;
  w.track = std::make_shared<const track::ReferencePath>(track::buildTrack(file, exact));
  w.name = w.track->name();
  w.cones = std::make_shared<const track::ConeIndex>(file.cones ? track::worldCones(*file.cones)
                                                                : std::vector<track::WorldCone>{});
  w.map = file.cones;
  return w;
}

}  // namespace codrive::sim
