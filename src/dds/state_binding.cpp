#include "dds/state_binding.hpp"

#include <algorithm>

#include "dds/header_fields.hpp"

namespace codrive::dds {

void DdsType<VehicleState>::toDds(const VehicleState& value, const StampClock& clock, Scratch&, type& out) {
  setHeader(out.header, clock, value.t_s, kFrameId);
  out.x_m = value.x_m;
  out.y_m = value.y_m;
  out.psi_rad = value.psi_rad;
  out.vx_mps = value.vx_mps;
  out.vy_mps = value.vy_mps;
  out.r_radps = value.r_radps;
  out.ax_mps2 = value.ax_mps2;
  out.ay_mps2 = value.ay_mps2;
  out.delta_rad = value.delta_rad;
  out.ddelta_radps = value.ddelta_radps;
  std::copy(value.omega_radps.begin(), value.omega_radps.end(), out.omega_radps);
}

bool DdsType<VehicleState>::fromDds(const type& in, const StampClock& clock, VehicleState& out) {
  if (!validTime(in.header.stamp)) return false;
  out.t_s = localTimeOf(in.header.stamp, clock);
  out.x_m = in.x_m;
  out.y_m = in.y_m;
  out.psi_rad = in.psi_rad;
  out.vx_mps = in.vx_mps;
  out.vy_mps = in.vy_mps;
  out.r_radps = in.r_radps;
  out.ax_mps2 = in.ax_mps2;
  out.ay_mps2 = in.ay_mps2;
  out.delta_rad = in.delta_rad;
  out.ddelta_radps = in.ddelta_radps;
  std::copy(in.omega_radps, in.omega_radps + 4, out.omega_radps.begin());
  return true;
}

}  // namespace codrive::dds
