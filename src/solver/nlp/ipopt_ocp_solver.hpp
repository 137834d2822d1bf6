#pragma once
// Solves an OcpNlp with Ipopt, exact sparse Jacobian and Hessian of the Lagrangian assembled
// stage by stage (block-banded, plus the wrap-around block of a periodic problem).
#include <string>
#include <vector>

#include "solver/nlp/ocp_nlp.hpp"
#include "solver/nlp/ocp_violation.hpp"

namespace codrive::solver {

struct IpoptSettings {
  double tolerance = 1e-8;            ///< Ipopt `tol`
  double constraint_tolerance = 1e-8; ///< Ipopt `constr_viol_tol`
  int max_iterations = 1000;
  double max_cpu_time_s = 120.0;
  int print_level = 0;                ///< 0 silent, 5 Ipopt's default log
  int threads = 2;                    ///< derivative evaluation threads
};

struct IpoptOcpResult {
  std::string status;       ///< "optimal", "acceptable", "infeasible", "max_iterations", ...
  bool optimal = false;     ///< Solve_Succeeded (or Solved_To_Acceptable_Level when allowed)
  int ipopt_status = 0;     ///< Ipopt's ApplicationReturnStatus
  int iterations = 0;
  double objective = 0.0;
  double solve_time_s = 0.0;
  double max_constraint_violation = 0.0;
  using Violation = OcpViolation;
  Violation worst;  ///< where the largest violation is
  std::vector<Eigen::VectorXd> z;  ///< N stage vectors [x_k; u_k]
  Eigen::VectorXd x_terminal;      ///< x_N (non-periodic problems)
};

IpoptOcpResult solveWithIpopt(const OcpNlp& problem, const IpoptSettings& settings = {});

}  // namespace codrive::solver
