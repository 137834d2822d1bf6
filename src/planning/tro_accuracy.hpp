#pragma once
// How far TRO's forward-Euler lap is from the model it stands for. Each stage is re-integrated
// from TRO's own state with its own inputs by classical RK4 in the spatial domain, in steps of
// about a millisecond of driving, and compared with TRO's next state: the local defect of the
// Euler step. A whole lap integrated open loop is no measure (the car's heading and lateral
// offset drift without a driver, whatever the integrator), a stage is. Also: where the Euler
// step is unstable for the lateral modes (|1 + ds lambda| > 1 for an eigenvalue of the (v_y, r)
// block of the spatial Jacobian), which happens at low speed.
#include <string>
#include <vector>

#include "model/vehicle_params.hpp"
#include "planning/tro.hpp"

namespace codrive::planning {

struct TroAccuracy {
  double fine_step_s = 1e-3;          ///< RK4 step, in time of driving
  double lap_time_fine_s = 0.0;       ///< the stages' times from the fine integration
  double lap_time_euler_s = 0.0;      ///< TRO's sum of ds / s_dot
  /// Largest |fine - TRO| next state over the stages, per state (SI units), and where.
  std::vector<double> max_defect;     ///< size kNx
  std::vector<double> max_defect_s_m; ///< size kNx
  std::vector<double> rms_defect;     ///< size kNx
  int euler_unstable_stages = 0;      ///< lateral modes amplified by the Euler step
  double fastest_unstable_vx_mps = 0.0;  ///< highest stage speed among those (0: none)
  double slowest_vx_mps = 0.0;        ///< the lap's lowest stage speed
};

/// Re-integrates every stage of an optimal TRO lap (r.x, r.u on r.path).
TroAccuracy troAccuracy(const model::VehicleParams& p, const TroResult& r, double fine_step_s = 1e-3);

/// One line for the user, e.g. "RK4 re-integration (1 ms): lap 23.862 s (Euler 23.871 s); largest
/// defect per stage: n 17.6 mm, ...; Euler unstable for the lateral modes on 3 stages (up to 6.962 m/s)".
std::string troAccuracyText(const TroAccuracy& a);

}  // namespace codrive::planning
