#pragma once
// The world the car drives in: the true track and the cones on the ground. The plant starts on
// it, laps are timed and the car is scored on it; the stack plans on its own map of it
// (RaceSetup::track), which a mapping run may have got wrong.
#include <memory>
#include <optional>
#include <string>

#include "track/body_clearance.hpp"
#include "track/reference_path.hpp"

namespace codrive::sim {

struct World {
  std::string name;
  /// The real track: its edges are where the file puts them (no margin taken off).
  std::shared_ptr<const track::ReferencePath> track;
  /// Every cone on the ground (both boundaries and the orange ones); none for a centre line.
  std::shared_ptr<const track::ConeIndex> cones;
  /// The cone map as the file has it (nullopt for a centre line), for the report's drawing.
  std::optional<track::ConeMap> map;
};

/// The world of a track file already read. Bad input -> InputError.
World worldOf(const track::TrackFile& file);

}  // namespace codrive::sim
