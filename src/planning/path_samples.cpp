#include "planning/path_samples.hpp"

#include <cmath>

namespace codrive::planning {

PathSamples circleSamples(double radius_m, double width_left_m, double width_right_m, double ds_m) {
  PathSamples p;
  p.length_m = 2.0 * M_PI * std::abs(radius_m);
  const int n = std::max(4, static_cast<int>(std::lround(p.length_m / ds_m)));
  p.ds_m = p.length_m / n;
  for (int k = 0; k < n; ++k) {
    p.s_m.push_back(k * p.ds_m);
    p.kappa_radpm.push_back(1.0 / radius_m);
    p.width_left_m.push_back(width_left_m);
    p.width_right_m.push_back(width_right_m);
  }
  return p;
}

}  // namespace codrive::planning
