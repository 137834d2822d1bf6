#pragma once
// Per-wheel torque limit from the motor's torque and power limits at the current wheel speed.
#include "control/llc_vehicle.hpp"

namespace codrive::control {

/// min(T_max, P_max / |omega|) per wheel; a non-finite wheel speed gives T_max.
WheelArray wheelTorqueLimits_nm(const LlcVehicle& vehicle, const WheelArray& omega_radps);

/// The symmetric box -limit <= T_i <= limit the allocator works in, and its total.
struct TorqueBox {
  WheelArray lower_nm{};
  double total_nm = 0.0;  ///< sum of the upper limits
};
TorqueBox torqueBox(const WheelArray& limit_nm);

}  // namespace codrive::control
