#include "solver/qp/qp_settings.hpp"

namespace codrive::solver {

const char* toString(QpStatus status) {
  switch (status) {
    case QpStatus::Solved: return "solved";
    case QpStatus::MaxIterations: return "max_iterations";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::NumericalFailure: return "numerical_failure";
    case QpStatus::Timeout: return "timeout";
  }
  return "unknown";
}

}  // namespace codrive::solver
