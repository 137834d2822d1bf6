#pragma once
// A pose relative to the track's centre line.

namespace codrive::track {

struct FrenetPose {
  double s_m = 0.0;     ///< arc length along the centre line, in [0, length)
  double n_m = 0.0;     ///< lateral offset, positive to the left of the driving direction
  double mu_rad = 0.0;  ///< heading relative to the centre line, wrapped to (-pi, pi]
};

}  // namespace codrive::track
