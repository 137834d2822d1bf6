#pragma once
// The TRO solution as a racing line in the plane: positions, heading and curvature of the
// driven line, with the states and inputs along it. Also the sampling of a track for TRO.
#include <vector>

#include "planning/tro.hpp"
#include "track/reference_path.hpp"

namespace codrive::planning {

struct Raceline {
  std::vector<double> s_m;          ///< progress along the track's centre line
  std::vector<double> x_m, y_m;     ///< position of the centre of gravity
  std::vector<double> psi_rad;      ///< vehicle heading (0 = +x, counter-clockwise)
  std::vector<double> course_rad;   ///< direction of travel, psi + side slip
  std::vector<double> kappa_radpm;  ///< curvature of the driven line
  std::vector<double> arc_m;        ///< arc length along the driven line
  std::vector<double> speed_mps;    ///< |v|
  std::vector<double> ax_mps2;      ///< d|v|/dt along the line
  std::vector<model::State> x;
  std::vector<model::Input> u;
  std::vector<double> t_s;
  double lap_time_s = 0.0;
  double length_m = 0.0;            ///< length of the driven line
  int size() const { return static_cast<int>(s_m.size()); }
};

/// Samples a track at equal spacing close to ds_m (the loop closes exactly).
PathSamples samplePath(const track::ReferencePath& path, double ds_m);

Raceline makeRaceline(const TroResult& tro, const track::ReferencePath& centre);

}  // namespace codrive::planning
