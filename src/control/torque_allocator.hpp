#pragma once
// Wheel torques from a total torque and a yaw moment (the paper's torque split):
//  1. base split tau'_i = tau_total * Fz_i / sum(Fz): equal left/right, scaled by normal load;
//  2. the yaw moment still missing, tau_z - M(tau'), where M counts the drive force of the
//     steered front wheels along their heading (arms (t/2) cos(delta) -+ l_F sin(delta));
//  3. that moment is shared between the axles in proportion to their normal load and turned
//     into the torque differences of tau = tau' + [dtau_F, -dtau_F, dtau_R, -dtau_R]. With the
//     paper's pattern a positive dtau adds torque on the LEFT wheels, i.e. a clockwise moment;
//     a positive (counter-clockwise) tau_z therefore gives negative dtau: more torque right.
//  4. wheel limits. Inside the limits the result meets the total and the moment exactly. When a
//     wheel would exceed its limit the torques are the solution of a small box-constrained
//     least-squares problem with the priority (1) the yaw moment (vehicle stability; weight
//     1000), (2) the total torque, (3) closeness to the unlimited split; solved exactly by
//     enumerating the 81 active sets of the four boxes (cheap and allocation-free).
#include <array>

#include "control/wheel_geometry.hpp"
#include "core/signals.hpp"

namespace codrive::control {

/// Yaw moment (counter-clockwise positive) of the wheels' longitudinal forces tau_i / R, the
/// front ones acting along the steered heading delta.
double wheelYawMoment_nm(const WheelArray& torque_nm, double delta_rad,
                         const WheelGeometry& geometry, double wheel_radius_m);

struct TorqueAllocation {
  WheelArray torque_nm{};         ///< final wheel torques
  WheelArray base_torque_nm{};    ///< load-proportional split tau'
  double delta_front_nm = 0.0;    ///< dtau_F (paper's sign: + on the left wheel)
  double delta_rear_nm = 0.0;     ///< dtau_R
  double total_nm = 0.0;          ///< achieved sum of wheel torques
  double yaw_moment_nm = 0.0;     ///< achieved yaw moment
  std::array<bool, 4> at_limit{}; ///< wheel ended on its limit
  bool limited = false;           ///< the unlimited split violated a wheel limit
};

class TorqueAllocator {
 public:
  TorqueAllocator(const WheelGeometry& geometry, double wheel_radius_m);

  /// lower/upper: per-wheel torque limits (lower <= 0 <= upper expected; swapped if reversed).
  /// Non-finite demands count as zero; non-finite or non-positive loads as an equal split.
  TorqueAllocation allocate(double total_torque_nm, double yaw_moment_nm,
                            const WheelArray& normal_load_n, double delta_rad,
                            const WheelArray& lower_nm, const WheelArray& upper_nm) const;

 private:
  WheelGeometry geometry_;
  double wheel_radius_m_;
};

}  // namespace codrive::control
