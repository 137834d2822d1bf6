#include "solver/qp/qp_settings.hpp"

namespace codrive::solver {

const char* toString(QpStatus status) {
  switch (status) {
    case QpStatus::Solved: return "solved";
    case QpStatus::MaxIterations: return "max_iterations";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::NumericalFailure: return "numerical_failure";
    case QpStatus::Deadline: return "deadline";
  }
  return "unknown";
}

QpSettings realTimeQpSettings() {
  QpSettings s;
  s.tol_stationarity = s.tol_equality = s.tol_inequality = 1e-6;
  s.tol_complementarity = 1e-7;
  s.refinement_steps = 1;
  s.min_infeasibility_multiplier = 1e9;
  s.max_iterations = 50;
  // A start closer to the bounds with larger multipliers: 15 % fewer iterations on the MPC's QPs
  // (cold, dumps of FSG 2019, FSG 2023 and the baseline: 11.6 / 12.7 / 13.5 -> 9.7 / 10.6 / 11.7)
  s.mu0 = 10.0;
  s.min_initial_slack = 0.03;
  // A corrector after a short step: the rare QP (1 in 3000 ticks) in which two nearly dependent
  // rows (one track edge at consecutive stages) trade which one is active stalled for 50-200
  // iterations, every step cut by that pair; corrected it takes about 20. Tried only after a
  // step below 0.7 it costs no more than it saves (dumps: mean time -5 / -3 / 0 %, worst
  // 19 / 17 / 17 -> 15 / 15 / 16 iterations); after every short step (< 1) it costs 13 % more.
  s.centrality_correctors = 1;
  s.centrality_below_step = 0.7;
  return s;
}

}  // namespace codrive::solver
