#pragma once
// Per-wheel torque limit from the motor's torque and power limits at the current wheel speed.
#include "control/llc_vehicle.hpp"

namespace codrive::control {

/// min(T_max, P_max / |omega|) per wheel; a non-finite wheel speed gives T_max.
WheelArray wheelTorqueLimits_nm(const LlcVehicle& vehicle, const WheelArray& omega_radps);

}  // namespace codrive::control
