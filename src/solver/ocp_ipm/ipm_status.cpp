#include "solver/ocp_ipm/ipm_settings.hpp"

namespace codrive::solver {

const char* statusName(OcpIpmStatus s) {
  switch (s) {
    case OcpIpmStatus::kOptimal: return "optimal";
    case OcpIpmStatus::kAcceptable: return "acceptable";
    case OcpIpmStatus::kMaxIterations: return "max_iterations";
    case OcpIpmStatus::kTimeLimit: return "time_limit";
    case OcpIpmStatus::kInfeasible: return "infeasible";
    case OcpIpmStatus::kRestorationFailed: return "restoration_failed";
    case OcpIpmStatus::kNonFinite: return "non_finite";
    case OcpIpmStatus::kLinearSolverFailed: return "step_computation_failed";
  }
  return "internal_error";
}

}  // namespace codrive::solver
