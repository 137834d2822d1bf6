#pragma once
// TRO's initial guess: every stage on the centre line in the model's quasi-steady trim for its
// curvature and the centre-line speed profile: yaw rate r = v kappa, and v_y, delta, F_M such
// that the dynamic model's v_y and r stay constant while v_x changes at the profile's a_x
// (M_tv = 0). The rates dF_M and ddelta join the stages. A guess this close to the dynamics lets
// the optimiser start from nearly feasible, physically consistent states.
#include <vector>

#include "model/state_layout.hpp"
#include "model/vehicle_params.hpp"
#include "planning/path_samples.hpp"
#include "planning/speed_profile.hpp"

namespace codrive::planning {

struct TroInitialGuess {
  std::vector<model::State> x;
  std::vector<model::Input> u;
  int trimmed_stages = 0;  ///< stages where the trim converged (the others keep the kinematic guess)
};

/// The trim at speed v_x (m/s), acceleration a_x (m/s^2) and curvature kappa (1/m) on the centre
/// line; returns false (and the kinematic bicycle's state) when the trim does not converge or
/// leaves the tyres' peak slip or the actuator ranges.
bool quasiSteadyTrim(const model::VehicleParams& p, double vx_mps, double ax_mps2, double kappa_radpm, model::State& x);

/// The guess for every stage of the periodic path.
TroInitialGuess troInitialGuess(const model::VehicleParams& p, const PathSamples& path, const SpeedProfile& profile,
                                double vx_min_mps);

}  // namespace codrive::planning
