#include "planning/tro.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "planning/speed_profile.hpp"
#include "planning/tro_nlp.hpp"
#include "solver/ocp_ipm/ocp_ipm_solver.hpp"

namespace codrive::planning {

const model::State& stateScale() {
  static const model::State s = (model::State() << 1.0, 0.2, 10.0, 1.0, 1.0, 1000.0, 0.2).finished();
  return s;
}
const model::Input& inputScale() {
  static const model::Input s = (model::Input() << 1e4, 1.0, 500.0).finished();
  return s;
}

namespace {

using model::kNu;
using model::kNx;

/// The worst violation in physical terms: which row or variable, by how much, where.
template <class Solution>
std::string describeViolation(const Solution& sol, const PathSamples& path) {
  using Kind = typename Solution::Violation::Kind;
  const auto& w = sol.worst;
  if (w.kind == Kind::kNone || sol.max_constraint_violation <= 1e-6) return "";
  std::ostringstream os;
  os.precision(3);
  double amount = sol.max_constraint_violation;
  switch (w.kind) {
    case Kind::kDynamics:
      amount *= stateScale()(w.index);
      os << "dynamics of " << model::stateName(w.index);
      break;
    case Kind::kPathConstraint:
      os << model::constraintName(w.index);
      break;
    default:
      if (w.index < kNx) {
        amount *= stateScale()(w.index);
        os << "bound of " << model::stateName(w.index);
      } else {
        amount *= inputScale()(w.index - kNx);
        os << "bound of " << model::inputName(w.index - kNx);
      }
  }
  const int k = std::clamp(w.stage, 0, path.size() - 1);
  os << " by " << amount << " at s = " << path.s_m[k] << " m";
  return os.str();
}

}  // namespace

TroResult solveTro(const model::VehicleParams& vehicle, const PathSamples& path, const TroSettings& settings) {
  TroResult r;
  r.path = path;
  const SpeedProfile guess = centreLineSpeedProfile(vehicle, path, settings.vmax_mps);
  r.centre_line_lap_time_s = guess.lap_time_s;
  TroNlp nlp(vehicle, path, settings, guess);
  checkTroSolverName(settings.solver);
  r.solver = settings.solver;
  std::vector<Eigen::VectorXd> z;
  // either solver's result, as TRO reports it
  auto take = [&](auto&& sol, std::string status) {
    r.status = std::move(status);
    r.optimal = sol.optimal;
    r.iterations = sol.iterations;
    r.solve_time_s = sol.solve_time_s;
    r.max_constraint_violation = sol.max_constraint_violation;
    r.worst_violation = describeViolation(sol, path);
    z = std::move(sol.z);
  };
  if (settings.solver == "ipopt") {
    solver::IpoptOcpResult sol = solver::solveWithIpopt(nlp, settings.ipopt);
    take(sol, sol.status);
  } else {
    solver::OcpIpmResult sol = solver::solveWithOcpIpm(nlp, settings.ocp_ipm);
    take(sol, solver::statusName(sol.status));
    if (!sol.optimal && settings.ipopt_fallback) {
      // the reference solver takes over, and the status says so: e.g. the own solver stalls at an
      // acceptable point on the default circuit without torque vectoring
      const double own_time_s = r.solve_time_s;
      const std::string own_status = "codrive " + r.status;
      solver::IpoptOcpResult ref = solver::solveWithIpopt(nlp, settings.ipopt);
      take(ref, ref.status + " (ipopt, after " + own_status + ")");
      r.solve_time_s += own_time_s;
      r.solver = "ipopt";
    }
  }
  const int n = path.size();
  if (static_cast<int>(z.size()) != n) return r;
  r.x.resize(n);
  r.u.resize(n);
  r.t_s.resize(n);
  double t = 0.0;
  for (int k = 0; k < n; ++k) {
    r.x[k] = z[k].head<kNx>().cwiseProduct(stateScale());
    r.u[k] = z[k].tail<kNu>().cwiseProduct(inputScale());
    r.t_s[k] = t;
    t += path.ds_m / model::progressRate(r.x[k], path.kappa_radpm[k]);
  }
  r.lap_time_s = t;
  r.substeps = nlp.substeps();
  return r;
}

std::vector<int> troStageSubsteps(const std::vector<double>& guess_vx_mps, const TroSettings& settings) {
  std::vector<int> m(guess_vx_mps.size(), 1);
  for (std::size_t k = 0; k < m.size(); ++k) {
    const double v = std::max(guess_vx_mps[k], settings.vx_min_mps);
    if (v >= settings.substeps_below_mps) continue;
    const double ratio = settings.substeps_below_mps / v;
    m[k] = std::clamp(static_cast<int>(std::ceil(ratio * ratio)), 1, std::max(1, settings.max_substeps));
  }
  return m;
}

std::string troFailureText(const TroResult& r) {
  std::string text = (r.solver.empty() ? std::string() : r.solver + ": ") + r.status;
  if (!r.worst_violation.empty()) text += " (worst: " + r.worst_violation + ")";
  auto startsWith = [&](const char* s) { return r.status.rfind(s, 0) == 0; };
  if (startsWith("time_limit") || startsWith("max_iterations"))
    text += "; " + std::to_string(r.path.size()) + " stages after " + std::to_string(r.iterations) +
            " iterations: a coarser grid (--ds) makes a long track's problem smaller";
  return text;
}

}  // namespace codrive::planning
