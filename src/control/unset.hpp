#pragma once
// The value of a controller parameter no file has set.
#include <limits>

namespace codrive::control {

/// The controllers' tuning comes from config/llc.yaml (loadLlcConfig) and their vehicle data from
/// the vehicle file (llcVehicleFrom); the parameter structs have no values of their own, and the
/// controllers reject what is left unset.
inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

}  // namespace codrive::control
