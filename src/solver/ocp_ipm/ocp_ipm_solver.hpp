#pragma once
// codrive's interior-point solver for stage-wise NLPs (OcpNlp), periodic or not. It follows
// Ipopt's primal-dual barrier method (Waechter & Biegler 2006): slacks for the path-constraint
// rows, bounds as log barriers with a monotone (Fiacco-McCormick) barrier update, fraction to the
// boundary, a filter line search with second-order correction (and Ipopt's filter reset), and
// inertia correction by regularising the Hessian. No restoration phase: a line search that finds
// no acceptable step ends the solve as infeasible (or restoration_failed at a feasible point). Exact stage Hessians come from the problem. Each Newton step
// condenses the bound and slack terms into the stage Hessians and solves the stage-structured
// system with one Riccati recursion (StageRiccati), so an iteration is O(N). All storage is
// sized in the constructor; with one thread an iteration does not allocate.
#include <memory>

#include "solver/nlp/ocp_nlp.hpp"
#include "solver/ocp_ipm/ipm_settings.hpp"

namespace codrive::solver {

class OcpIpmSolver {
 public:
  OcpIpmSolver(const OcpNlp& problem, const OcpIpmSettings& settings = {});
  ~OcpIpmSolver();
  /// Solves from the problem's initial guess. Never throws on a numerical failure: the status says.
  OcpIpmResult solve();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

inline OcpIpmResult solveWithOcpIpm(const OcpNlp& problem, const OcpIpmSettings& settings = {}) {
  return OcpIpmSolver(problem, settings).solve();
}

}  // namespace codrive::solver
