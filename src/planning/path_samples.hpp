#pragma once
// The reference path sampled at equal arc length: everything TRO and the speed profile need
// from the track (the s-dependent data is evaluated outside the optimisation).
#include <vector>

namespace codrive::planning {

struct PathSamples {
  double length_m = 0.0;             ///< lap length (the loop closes after N samples)
  double ds_m = 0.0;                 ///< spacing, length_m / N
  std::vector<double> s_m;           ///< k * ds_m, k = 0..N-1
  std::vector<double> kappa_radpm;   ///< curvature at s_k
  std::vector<double> width_left_m;  ///< N_L(s_k)
  std::vector<double> width_right_m; ///< N_R(s_k)
  int size() const { return static_cast<int>(s_m.size()); }
};

/// Samples of a circle of radius `radius_m` (> 0: counter-clockwise) with constant widths.
PathSamples circleSamples(double radius_m, double width_left_m, double width_right_m, double ds_m);

}  // namespace codrive::planning
