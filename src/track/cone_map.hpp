#pragma once
// Cone maps as read from a file: positions by role, each with its source line.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "track/text_input.hpp"

namespace codrive::track {

struct Cone {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  int line = 0;  ///< 1-based source line, 0 unknown
};

struct ConeMap {
  std::string file;
  std::vector<Cone> left;        ///< blue: left boundary in the driving direction
  std::vector<Cone> right;       ///< yellow: right boundary
  std::vector<Cone> orange;      ///< small orange (not used for the boundaries)
  std::vector<Cone> big_orange;  ///< start/finish
};

/// `tag,x,y[,...]` rows, optional header; tags blue, yellow, orange, big_orange.
ConeMap readConeCsv(const TextFile& file);
/// fssim layout (cones_left / cones_right / cones_orange / cones_orange_big of [x, y]) or
/// PacSim layout (track: left / right: [{position: [x, y, z], class}]).
ConeMap readConeYaml(const TextFile& file);

}  // namespace codrive::track
