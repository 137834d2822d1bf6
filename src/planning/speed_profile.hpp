#pragma once
// Quasi-steady-state speed profile along a fixed line (the centre line): the fastest speed the
// planning model's friction ellipse allows in every curve, with forward (traction, power) and
// backward (braking) passes. It is TRO's initial guess and the centre-line reference lap.
#include <vector>

#include "model/vehicle_params.hpp"
#include "planning/path_samples.hpp"

namespace codrive::planning {

struct SpeedProfile {
  std::vector<double> vx_mps;   ///< speed at each sample
  std::vector<double> ax_mps2;  ///< longitudinal acceleration at each sample
  double lap_time_s = 0.0;
};

SpeedProfile centreLineSpeedProfile(const model::VehicleParams& p, const PathSamples& path, double vmax_mps);

}  // namespace codrive::planning
