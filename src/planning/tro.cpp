#include "planning/tro.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "planning/ad_stage_nlp.hpp"
#include "planning/speed_profile.hpp"
#include "planning/tro_initial_guess.hpp"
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

constexpr int kNg = model::kNgTro;
using model::kNu;
using model::kNx;
using model::kNz;
using Z = Eigen::Matrix<double, kNz, 1>;

constexpr double kCostScale = 0.1;  // per-stage cost of order one for Ipopt

/// TRO as a stage-wise NLP in scaled variables z = [x / sx; u / su].
class TroNlp : public AdStageNlp<TroNlp, model::kNgTro> {
 public:
  TroNlp(const model::VehicleParams& p, const PathSamples& path, const TroSettings& s, const SpeedProfile& guess)
      : p_(p), path_(path), s_(s), guess_(guess), bounds_(model::boxBounds(p, s.vx_min_mps, std::min(s.vmax_mps, 90.0))) {
    if (!s.torque_vectoring) bounds_.u_lo(model::U::kMtv) = bounds_.u_hi(model::U::kMtv) = 0.0;
    if (s.trim_initial_guess) trim_ = troInitialGuess(p, path, guess, s.vx_min_mps);
  }

  int stages() const override { return path_.size(); }
  bool periodic() const override { return true; }

  model::PathPoint point(int k) const {
    return {path_.kappa_radpm[k], path_.width_left_m[k], path_.width_right_m[k]};
  }

  template <class T>
  void unscale(const Eigen::Matrix<T, kNz, 1>& z, model::StateT<T>& x, model::InputT<T>& u) const {
    for (int i = 0; i < kNx; ++i) x(i) = z(i) * stateScale()(i);
    for (int i = 0; i < kNu; ++i) u(i) = z(kNx + i) * inputScale()(i);
  }

  /// [F_k(z) (scaled next state); g_k(z)] and the stage cost, for any scalar type.
  template <class T>
  Eigen::Matrix<T, kNx + kNg, 1> stageFunctions(int k, const Eigen::Matrix<T, kNz, 1>& z) const {
    model::StateT<T> x;
    model::InputT<T> u;
    unscale(z, x, u);
    const model::PathPoint pp = point(k);
    const model::StateT<T> dxds = model::spatialDerivative(p_, x, u, pp.kappa_radpm);
    Eigen::Matrix<T, kNx + kNg, 1> out;
    for (int i = 0; i < kNx; ++i) out(i) = z(i) + path_.ds_m * dxds(i) / stateScale()(i);
    out.template tail<kNg>() = model::pathConstraints(p_, x, pp).template head<kNg>();
    return out;
  }
  template <class T>
  T stageCost(int k, const Eigen::Matrix<T, kNz, 1>& z) const {
    model::StateT<T> x;
    model::InputT<T> u;
    unscale(z, x, u);
    return kCostScale * model::stageCost(p_, s_.weights, x, u, path_.kappa_radpm[k]);
  }

  void stageBounds(int k, Eigen::Ref<Eigen::VectorXd> z_lo, Eigen::Ref<Eigen::VectorXd> z_hi,
                   Eigen::Ref<Eigen::VectorXd> g_lo, Eigen::Ref<Eigen::VectorXd> g_hi) const override {
    z_lo.head<kNx>() = bounds_.x_lo.cwiseQuotient(stateScale());
    z_hi.head<kNx>() = bounds_.x_hi.cwiseQuotient(stateScale());
    z_lo.tail<kNu>() = bounds_.u_lo.cwiseQuotient(inputScale());
    z_hi.tail<kNu>() = bounds_.u_hi.cwiseQuotient(inputScale());
    // n also stays between the track edges (implied by the track rows; helps the first steps)
    const double n_band = s_.centre_line_only ? 0.01 : 1e9;
    z_lo(model::X::kN) = -std::min(path_.width_right_m[k], n_band);
    z_hi(model::X::kN) = std::min(path_.width_left_m[k], n_band);
    g_lo.setConstant(-1e20);
    g_hi.setZero();
  }

  void initialGuess(int k, Eigen::Ref<Eigen::VectorXd> z) const override {
    if (s_.trim_initial_guess) {
      z.head<kNx>() = trim_.x[k].cwiseQuotient(stateScale());
      z.tail<kNu>() = trim_.u[k].cwiseQuotient(inputScale());
      return;
    }
    // The speed profile on the centre line with zero lateral states.
    const int n = stages(), k1 = (k + 1) % n;
    const double l = p_.wheelbase_m();
    const double v = std::max(guess_.vx_mps[k], s_.vx_min_mps), v1 = std::max(guess_.vx_mps[k1], s_.vx_min_mps);
    auto fm = [&](int i, double vi) {
      return std::clamp(model::straightLineMotorForce(p_, guess_.ax_mps2[i], vi), p_.fm_min_n, p_.fm_max_n);
    };
    auto delta = [&](int i) { return std::clamp(std::atan(l * path_.kappa_radpm[i]), -p_.delta_max_rad, p_.delta_max_rad); };
    model::State x;
    x << 0.0, 0.0, v, 0.0, v * path_.kappa_radpm[k], fm(k, v), delta(k);
    const double dt = path_.ds_m / v;
    model::Input u;
    u << std::clamp((fm(k1, v1) - fm(k, v)) / dt, -p_.dfm_max_nps, p_.dfm_max_nps),
        std::clamp((delta(k1) - delta(k)) / dt, -p_.ddelta_max_radps, p_.ddelta_max_radps), 0.0;
    z.head<kNx>() = x.cwiseQuotient(stateScale());
    z.tail<kNu>() = u.cwiseQuotient(inputScale());
  }

 private:
  const model::VehicleParams& p_;
  const PathSamples& path_;
  const TroSettings& s_;
  const SpeedProfile& guess_;
  model::Bounds bounds_;
  TroInitialGuess trim_;
};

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
  if (settings.solver == "ipopt") {
    solver::IpoptOcpResult sol = solver::solveWithIpopt(nlp, settings.ipopt);
    r.status = sol.status;
    r.optimal = sol.optimal;
    r.iterations = sol.iterations;
    r.solve_time_s = sol.solve_time_s;
    r.max_constraint_violation = sol.max_constraint_violation;
    r.worst_violation = describeViolation(sol, path);
    z = std::move(sol.z);
  } else {
    solver::OcpIpmResult sol = solver::solveWithOcpIpm(nlp, settings.ocp_ipm);
    r.status = solver::statusName(sol.status);
    r.optimal = sol.optimal;
    r.iterations = sol.iterations;
    r.solve_time_s = sol.solve_time_s;
    r.max_constraint_violation = sol.max_constraint_violation;
    r.worst_violation = describeViolation(sol, path);
    z = std::move(sol.z);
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
  return r;
}

void checkTroSolverName(const std::string& name) {
  if (name != "codrive" && name != "ipopt")
    throw std::invalid_argument("unknown TRO solver '" + name + "' (expected codrive or ipopt)");
}

std::string troFailureText(const TroResult& r) {
  std::string text = (r.solver.empty() ? std::string() : r.solver + ": ") + r.status;
  if (!r.worst_violation.empty()) text += " (worst: " + r.worst_violation + ")";
  if (r.status == "time_limit" || r.status == "max_iterations")
    text += "; " + std::to_string(r.path.size()) + " stages after " + std::to_string(r.iterations) +
            " iterations: a coarser grid (--ds) makes a long track's problem smaller";
  return text;
}

}  // namespace codrive::planning
