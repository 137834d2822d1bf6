#include "model/constraints.hpp"

namespace codrive::model {

Bounds boxBounds(const VehicleParams& p, double vx_min_mps, double vx_max_mps) {
  Bounds b;
  constexpr double kFree = 1e3;  // states without a physical box: generous validity range
  b.x_lo << -kFree, -1.2, vx_min_mps, -kFree, -kFree, p.fm_min_n, -p.delta_max_rad;
  b.x_hi << kFree, 1.2, vx_max_mps, kFree, kFree, p.fm_max_n, p.delta_max_rad;
  b.u_lo << -p.dfm_max_nps, -p.ddelta_max_radps, -p.mtv_max_nm;
  b.u_hi << p.dfm_max_nps, p.ddelta_max_radps, p.mtv_max_nm;
  return b;
}

}  // namespace codrive::model
