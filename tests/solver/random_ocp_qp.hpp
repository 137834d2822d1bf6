#pragma once
// Random well-posed OCP-QPs for the solver tests: strictly convex stage costs, mildly unstable
// dynamics, and bounds placed around a simulated trajectory so that the problem is feasible by
// construction while a strong linear cost pushes the optimum onto some of the bounds.
#include <cstdint>

#include "solver/qp/ocp_qp.hpp"

namespace codrive::solver::test {

struct RandomQpOptions {
  bool box_x = true;
  bool box_u = true;
  double inactive_fraction = 0.25;  ///< share of bound sides left at +-inf
  double soft_fraction = 0.0;       ///< share of finite sides made soft
  double gradient_scale = 3.0;      ///< size of the linear cost (larger: more active bounds)
  double dynamics_spread = 0.15;    ///< A = diag + spread * randn: larger is less stable
  double dynamics_diagonal = 1.0;
  std::uint32_t seed = 1;
};

OcpQp randomOcpQp(const OcpQpDims& dims, const RandomQpOptions& options);

}  // namespace codrive::solver::test
