#include "identify/model_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <array>
#include <cmath>

#include "model/bicycle_model.hpp"

namespace codrive::identify {
namespace {

namespace X = model::X;
constexpr double kFitSpeedMin_mps = 3.5;  // above LowSpeedBlend::v_dynamic_mps
constexpr double kStraight_rad = 0.02;
constexpr double kIzMaxRelativeCi = 0.2;
constexpr double kCombinedSlipShare = 0.75;  // of the lighter axle's static load: half its grip at mu 1.5
constexpr double kMaxRelativeCi = 0.5;   // beyond: the data hardly inform the parameter
enum Theta : int { kBf = 0, kCf, kDf, kBr, kCr, kDr, kCl, kIz, kNtheta };

/// One fit row in the model's terms.
struct Row {
  double vx, vy, r, r_dot, ax, ay, delta, fm, mtv;
  int log;
};

/// The planning model's lateral tyre has no combined slip: rows where the motor force takes a
/// large share of an axle's grip (launches, hard braking) would bias the tyre, so the lateral
/// and yaw balances leave them out. The threshold uses only measured figures (mass, axle
/// distances), so the selected rows do not depend on the starting values.
bool combinedSlip(const model::VehicleParams& base, const Row& w) {
  const double static_load_n =
      base.mass_kg * model::VehicleParams::kGravity_mps2 * std::min(base.lf_m, base.lr_m) / base.wheelbase_m();
  return std::abs(w.fm) > kCombinedSlipShare * static_load_n;
}

std::vector<Row> collectRows(const std::vector<DriveLog>& logs) {
  std::vector<Row> rows;
  for (std::size_t k = 0; k < logs.size(); ++k)
    for (std::size_t i = 0; i < logs[k].rows.size(); ++i) {
      if (!usableRow(logs[k], i)) continue;
      const LogSample& s = logs[k].rows[i];
      rows.push_back({s.vx_mps, s.vy_mps, s.r_radps, yawAcceleration(logs[k], i), s.ax_mps2, s.ay_mps2,
                      s.delta_rad, s.fm_n, s.mtv_nm, static_cast<int>(k)});
    }
  return rows;
}

model::VehicleParams withTheta(model::VehicleParams p, const Eigen::VectorXd& t) {
  p.tyre_front = {t(kBf), t(kCf), t(kDf)};
  p.tyre_rear = {t(kBr), t(kCr), t(kDr)};
  p.lift_coeff_ns2pm2 = t(kCl);
  p.yaw_inertia_kgm2 = t(kIz);
  return p;
}

model::TyreForcesT<double> forcesAt(const model::VehicleParams& p, const Row& w) {
  model::State x = model::State::Zero();
  x(X::kVx) = w.vx;
  x(X::kVy) = w.vy;
  x(X::kR) = w.r;
  x(X::kDelta) = w.delta;
  return model::tyreForces(p, x);
}

/// Residuals of the lateral and the yaw balance at one row, both in N.
void balanceResiduals(const model::VehicleParams& p, const Row& w, double& lateral_n, double& yaw_nm) {
  const model::TyreForcesT<double> f = forcesAt(p, w);
  const double sd = std::sin(w.delta), cd = std::cos(w.delta);
  const double front_n = w.fm * sd + f.fy_front_n * cd;
  lateral_n = p.mass_kg * w.ay - (f.fy_rear_n + front_n);
  yaw_nm = p.yaw_inertia_kgm2 * w.r_dot - (front_n * p.lf_m - f.fy_rear_n * p.lr_m + w.mtv);
}

double longitudinalResidual(const model::VehicleParams& p, const Row& w) {
  const model::TyreForcesT<double> f = forcesAt(p, w);
  return p.mass_kg * w.ax - (w.fm * (1.0 + std::cos(w.delta)) - f.fy_front_n * std::sin(w.delta) -
                             p.rolling_resistance_n - p.drag_coeff_ns2pm2 * w.vx * w.vx);
}

struct LinearFit {
  bool ok = false;
  Eigen::Vector2d value, ci95_half;
};

/// -(C_r0 + C_d v^2) = m a_x - F_M (1 + cos delta) + F_yF sin delta on the selected rows.
LinearFit fitResistances(const model::VehicleParams& p, const std::vector<Row>& rows, bool idle_only) {
  std::vector<const Row*> use;
  double v_lo = 1e9, v_hi = -1e9;
  const double idle_n = 0.01 * p.fm_max_n;
  for (const Row& w : rows) {
    if (std::abs(w.delta) > kStraight_rad) continue;
    if (idle_only && std::abs(w.fm) > idle_n) continue;
    use.push_back(&w);
    v_lo = std::min(v_lo, w.vx);
    v_hi = std::max(v_hi, w.vx);
  }
  LinearFit out;
  if (use.size() < 20 || v_hi - v_lo < 3.0) return out;
  Eigen::MatrixXd A(use.size(), 2);
  Eigen::VectorXd b(use.size());
  for (std::size_t i = 0; i < use.size(); ++i) {
    const Row& w = *use[i];
    const model::TyreForcesT<double> f = forcesAt(p, w);
    A(i, 0) = -1.0;
    A(i, 1) = -w.vx * w.vx;
    b(i) = p.mass_kg * w.ax - w.fm * (1.0 + std::cos(w.delta)) + f.fy_front_n * std::sin(w.delta);
  }
  const Eigen::Matrix2d AtA = A.transpose() * A;
  const Eigen::Vector2d x = AtA.ldlt().solve(A.transpose() * b);
  const double sigma2 = (A * x - b).squaredNorm() / static_cast<double>(use.size() - 2);
  const Eigen::Matrix2d cov = sigma2 * AtA.inverse();
  if (!x.allFinite() || !cov.allFinite()) return out;
  out.ok = true;
  out.value = x;
  out.ci95_half << 1.96 * std::sqrt(std::max(cov(0, 0), 0.0)), 1.96 * std::sqrt(std::max(cov(1, 1), 0.0));
  return out;
}

}  // namespace

bool usableRow(const DriveLog& log, std::size_t i) {
  const auto& rows = log.rows;
  if (rows.size() < 3 || rows[i].vx_mps < kFitSpeedMin_mps) return false;
  if (i == 0 || i + 1 >= rows.size()) return false;
  return rows[i + 1].t_s > rows[i - 1].t_s;
}

double yawAcceleration(const DriveLog& log, std::size_t i) {
  const auto& rows = log.rows;
  // Fourth-order central difference where the samples are evenly spaced: at 200 Hz the
  // second-order one's error (h^2 r''' / 6) biases the yaw inertia by about 1 % on a 2.5 Hz
  // sine steer.
  if (i >= 2 && i + 2 < rows.size()) {
    const double h = rows[i + 1].t_s - rows[i].t_s;
    const auto even = [&](std::size_t a) { return std::abs(rows[a + 1].t_s - rows[a].t_s - h) <= 1e-6 * h; };
    if (h > 0.0 && even(i - 2) && even(i - 1) && even(i + 1))
      return (rows[i - 2].r_radps - 8.0 * rows[i - 1].r_radps + 8.0 * rows[i + 1].r_radps - rows[i + 2].r_radps) /
             (12.0 * h);
  }
  const std::size_t a = i == 0 ? 0 : i - 1;
  const std::size_t b = std::min(i + 1, rows.size() - 1);
  const double dt = rows[b].t_s - rows[a].t_s;
  return dt > 0.0 ? (rows[b].r_radps - rows[a].r_radps) / dt : 0.0;
}

ModelFit fitPlanningModel(const std::vector<DriveLog>& logs, const model::VehicleParams& base) {
  ModelFit fit;
  fit.params = base;
  const std::vector<Row> rows = collectRows(logs);
  std::vector<Row> lateral_rows;
  for (const Row& w : rows)
    if (!combinedSlip(base, w)) lateral_rows.push_back(w);
  const double yaw_scale = 2.0 / base.wheelbase_m();  // N m -> N

  // 1. Tyres, lift and yaw inertia.
  Eigen::VectorXd theta0(kNtheta), lo(kNtheta), hi(kNtheta);
  theta0 << base.tyre_front.b_1, base.tyre_front.c_1, base.tyre_front.d_1, base.tyre_rear.b_1, base.tyre_rear.c_1,
      base.tyre_rear.d_1, base.lift_coeff_ns2pm2, base.yaw_inertia_kgm2;
  lo << 0.5, 0.3, 0.1, 0.5, 0.3, 0.1, 0.0, 1.0;
  hi << 100.0, 1.99, 5.0, 100.0, 1.99, 5.0, 50.0, 1e5;
  const int n_data = static_cast<int>(2 * lateral_rows.size());
  const ResidualFunction balance = [&](const Eigen::VectorXd& t, Eigen::VectorXd& r, Eigen::MatrixXd*) {
    const model::VehicleParams p = withTheta(base, t);
    r.resize(n_data);
    for (std::size_t i = 0; i < lateral_rows.size(); ++i) {
      double lat = 0.0, yaw = 0.0;
      balanceResiduals(p, lateral_rows[i], lat, yaw);
      r(2 * i) = lat;
      r(2 * i + 1) = yaw * yaw_scale;
    }
  };
  // Central differences: eight parameters, cheap residuals; exact enough for LM and the covariance.
  const ResidualFunction residuals = [&](const Eigen::VectorXd& t, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    balance(t, r, nullptr);
    if (J) *J = finiteDifferenceJacobian(balance, t);
  };
  // Parameters the data hardly inform are held at their starting values and the rest refitted;
  // an axle's B, C and D go together (a curve of mixed origin would describe no tyre).
  std::array<bool, kNtheta> kept{};
  LmResult lm;
  for (int pass = 0; pass < 5; ++pass) {  // each pass holds one more group at most: 4 groups
    Eigen::VectorXd lo_pass = lo, hi_pass = hi;
    for (int i = 0; i < kNtheta; ++i)
      if (kept[i]) lo_pass(i) = hi_pass(i) = theta0(i);
    lm = lateral_rows.empty() ? LmResult{} : solveLevenbergMarquardt(residuals, theta0, lo_pass, hi_pass);
    if (!lm.ok() || lm.ci95_half.size() != kNtheta) break;
    const auto uninformed = [&](int i, double max_relative_ci) {
      return !kept[i] && !(lm.ci95_half(i) < max_relative_ci * std::abs(lm.theta(i)));
    };
    bool changed = false;
    for (int axle : {kBf, kBr})
      if (uninformed(axle, kMaxRelativeCi) || uninformed(axle + 1, kMaxRelativeCi) || uninformed(axle + 2, kMaxRelativeCi)) {
        kept[axle] = kept[axle + 1] = kept[axle + 2] = changed = true;
      }
    if (uninformed(kCl, kMaxRelativeCi)) kept[kCl] = changed = true;
    if (uninformed(kIz, kIzMaxRelativeCi)) kept[kIz] = changed = true;  // no yaw transients in the data
    if (!changed) break;
  }
  fit.lm_status = lm.status;
  fit.lm_iterations = lm.iterations;
  const bool lm_ok = lm.ok() && lm.ci95_half.size() == kNtheta;
  const Eigen::VectorXd theta = lm_ok ? lm.theta : theta0;
  fit.params = withTheta(base, theta);
  const char* names[kNtheta] = {"tyre.front.pacejka_b_1", "tyre.front.pacejka_c_1", "tyre.front.pacejka_d_1",
                                "tyre.rear.pacejka_b_1",  "tyre.rear.pacejka_c_1",  "tyre.rear.pacejka_d_1",
                                "aero.lift_coeff_ns2pm2", "chassis.yaw_inertia_kgm2"};
  const char* units[kNtheta] = {"1/rad", "1", "1", "1/rad", "1", "1", "N s^2/m^2", "kg m^2"};
  for (int i = 0; i < kNtheta; ++i) {
    ParameterEstimate e{names[i], units[i], theta(i), 0.0, lm_ok && !kept[i]};
    if (e.identified) e.ci95_half = lm.ci95_half(i);
    e.at_bound = e.identified && (theta(i) <= lo(i) || theta(i) >= hi(i));
    fit.parameters.push_back(e);
  }

  // 2. Resistances.
  LinearFit res = fitResistances(fit.params, rows, true);
  if (!res.ok) res = fitResistances(fit.params, rows, false);
  const bool res_ok = res.ok && res.value(0) >= 0.0 && res.value(1) >= 0.0;
  if (res_ok) {
    fit.params.rolling_resistance_n = res.value(0);
    fit.params.drag_coeff_ns2pm2 = res.value(1);
  }
  fit.parameters.push_back({"aero.drag_coeff_ns2pm2", "N s^2/m^2", fit.params.drag_coeff_ns2pm2,
                            res_ok ? res.ci95_half(1) : 0.0, res_ok});
  fit.parameters.push_back({"aero.rolling_resistance_n", "N", fit.params.rolling_resistance_n,
                            res_ok ? res.ci95_half(0) : 0.0, res_ok});

  // Residuals of the fitted equations per log.
  std::vector<double> lat2(logs.size(), 0.0), yaw2(logs.size(), 0.0), lon2(logs.size(), 0.0);
  std::vector<int> n(logs.size(), 0), n_lat(logs.size(), 0);
  for (const Row& w : rows) {
    const double lon = longitudinalResidual(fit.params, w);
    lon2[w.log] += lon * lon;
    ++n[w.log];
    if (combinedSlip(base, w)) continue;
    double lat = 0.0, yaw = 0.0;
    balanceResiduals(fit.params, w, lat, yaw);
    lat2[w.log] += lat * lat;
    yaw2[w.log] += yaw * yaw;
    ++n_lat[w.log];
  }
  for (std::size_t k = 0; k < logs.size(); ++k) {
    FitResidual r;
    r.source = logs[k].name;
    r.rows = n[k];
    if (n[k] > 0) r.longitudinal_rms_n = std::sqrt(lon2[k] / n[k]);
    if (n_lat[k] > 0) {
      r.lateral_rms_n = std::sqrt(lat2[k] / n_lat[k]);
      r.yaw_rms_nm = std::sqrt(yaw2[k] / n_lat[k]);
    }
    fit.residuals.push_back(r);
  }
  return fit;
}

}  // namespace codrive::identify
