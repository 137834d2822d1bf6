#include "control/wheel_torque_limits.hpp"

#include <algorithm>
#include <cmath>

namespace codrive::control {

WheelArray wheelTorqueLimits_nm(const LlcVehicle& vehicle, const WheelArray& omega_radps) {
  WheelArray limit{};
  for (int i = 0; i < 4; ++i) {
    const double omega = std::abs(omega_radps[i]);
    limit[i] = vehicle.torque_max_nm;
    if (std::isfinite(omega) && omega * vehicle.torque_max_nm > vehicle.power_max_w) {
      limit[i] = vehicle.power_max_w / omega;
    }
  }
  return limit;
}

TorqueBox torqueBox(const WheelArray& limit_nm) {
  TorqueBox box;
  for (int i = 0; i < 4; ++i) {
    box.lower_nm[i] = -limit_nm[i];
    box.total_nm += limit_nm[i];
  }
  return box;
}

}  // namespace codrive::control
