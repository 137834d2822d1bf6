#include "identify/model_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/statistics.hpp"
#include "identify/block_least_squares.hpp"
#include "identify/fit_segments.hpp"
#include "model/bicycle_model.hpp"

namespace codrive::identify {
namespace {

namespace X = model::X;
enum Theta : int { kBf = 0, kCf, kDf, kBr, kCr, kDr, kCl, kIz, kNtheta };
const char* const kNames[kNtheta] = {"tyre.front.pacejka_b_1", "tyre.front.pacejka_c_1", "tyre.front.pacejka_d_1",
                                     "tyre.rear.pacejka_b_1",  "tyre.rear.pacejka_c_1",  "tyre.rear.pacejka_d_1",
                                     "aero.lift_coeff_ns2pm2", "chassis.yaw_inertia_kgm2"};

/// A planning parameter's unit, as its settings table gives it.
std::string unitOf(const std::string& key) {
  if (const auto* k = core::findSetting(model::vehicleParamsTable(), key)) return k->unit;
  throw std::logic_error("no planning parameter " + key);
}
/// Parameters identified together: an axle's curve, the lift, the yaw inertia.
const std::vector<std::vector<int>> kGroups = {{kBf, kCf, kDf}, {kBr, kCr, kDr}, {kCl}, {kIz}};
constexpr double kStraight_rad = 0.02;
constexpr double kRobustSpread = 1.4826;  // MAD -> standard deviation of a normal distribution
constexpr double kLongitudinalCluster_s = 0.5;

model::VehicleParams withTheta(model::VehicleParams p, const Eigen::VectorXd& t) {
  p.tyre_front = {t(kBf), t(kCf), t(kDf)};
  p.tyre_rear = {t(kBr), t(kCr), t(kDr)};
  p.lift_coeff_ns2pm2 = t(kCl);
  p.yaw_inertia_kgm2 = t(kIz);
  return p;
}

Eigen::VectorXd thetaOf(const model::VehicleParams& p) {
  Eigen::VectorXd t(kNtheta);
  t << p.tyre_front.b_1, p.tyre_front.c_1, p.tyre_front.d_1, p.tyre_rear.b_1, p.tyre_rear.c_1, p.tyre_rear.d_1,
      p.lift_coeff_ns2pm2, p.yaw_inertia_kgm2;
  return t;
}

/// Physical bounds of theta (B, C, D per axle, C_l, I_z): C below 2 keeps the curve's peak.
Eigen::VectorXd thetaLower() {
  Eigen::VectorXd t(kNtheta);
  t << 0.5, 0.3, 0.1, 0.5, 0.3, 0.1, 0.0, 1.0;
  return t;
}
Eigen::VectorXd thetaUpper() {
  Eigen::VectorXd t(kNtheta);
  t << 100.0, 1.99, 5.0, 100.0, 1.99, 5.0, 50.0, 1e5;
  return t;
}

/// Why a parameter whose interval is too wide is not identified.
std::string uninformedReason(double max_relative_ci95) {
  return "the logs do not inform it: ci95 wider than " +
         std::to_string(static_cast<int>(std::lround(100.0 * max_relative_ci95))) + " % of the value";
}

using core::kNormal975;
using core::studentT975;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double huberRootWeight(double error, double scale, double k) {
  const double u = std::abs(error) / scale;
  return u <= k ? 1.0 : std::sqrt(k / u);
}

/// The lateral output-error problem: one block per window; its locals v_y0, r0 and (with a v_y
/// signal) the v_y offset. Residuals per row: r, then a_y and v_y where logged.
class LateralProblem final : public BlockResiduals {
 public:
  enum Channel : int { kR = 0, kAy, kVy };

  LateralProblem(const model::VehicleParams& base, const std::vector<Segment>& segments, std::vector<Window> windows)
      : base_(base), segments_(segments), windows_(std::move(windows)), root_weights_(windows_.size()) {
    for (std::size_t w = 0; w < windows_.size(); ++w)
      root_weights_[w] = Eigen::VectorXd::Ones(rowsOf(static_cast<int>(w)) * channelCount(static_cast<int>(w)));
  }
  int globals() const override { return kNtheta; }
  int blocks() const override { return static_cast<int>(windows_.size()); }
  int locals(int w) const override { return channelsOf(w).vy ? 3 : 2; }
  int residuals(int w) const override { return rowsOf(w) * channelCount(w); }
  bool evaluate(int w, const Eigen::VectorXd& theta, const Eigen::VectorXd& local, Eigen::VectorXd& r) const override {
    r.resize(residuals(w));
    const Eigen::VectorXd& root_w = root_weights_[w];
    const bool finite = forEachError(w, theta, local, [&](int i, int channel, double e) {
      r(i) = root_w(i) * e / scale_[channel];
    });
    return finite && r.allFinite();
  }

  /// Re-estimates each signal's robust spread and the Huber weights at (theta, locals).
  void reweight(const Eigen::VectorXd& theta, const std::vector<Eigen::VectorXd>& locals, double k) {
    std::array<std::vector<double>, 3> abs_errors;
    std::vector<Eigen::VectorXd> errors(windows_.size());
    for (int w = 0; w < blocks(); ++w) {
      errors[w].resize(residuals(w));
      const bool finite = forEachError(w, theta, locals[w], [&](int i, int channel, double e) {
        errors[w](i) = e;
        abs_errors[channel].push_back(std::abs(e));
      });
      if (!finite) errors[w].resize(0);
    }
    for (int c = 0; c < 3; ++c)
      if (!abs_errors[c].empty()) scale_[c] = std::max(kRobustSpread * median(abs_errors[c]), kScaleFloor[c]);
    for (int w = 0; w < blocks(); ++w)
      for (int i = 0; i < errors[w].size(); ++i)
        root_weights_[w](i) = huberRootWeight(errors[w](i), scale_[channelOf(w, i)], k);
  }

  /// Raw prediction errors of window w at (theta, locals): sums of squares per channel, rows.
  void errorSums(int w, const Eigen::VectorXd& theta, const Eigen::VectorXd& local, std::array<double, 3>& sum2,
                 int& rows) const {
    if (forEachError(w, theta, local, [&](int, int channel, double e) { sum2[channel] += e * e; })) rows += rowsOf(w);
  }

  std::vector<Eigen::VectorXd> initialLocals() const {
    std::vector<Eigen::VectorXd> l;
    for (int w = 0; w < blocks(); ++w) {
      const Segment& s = segments_[windows_[w].segment];
      const int i = windows_[w].begin;
      Eigen::VectorXd x = Eigen::VectorXd::Zero(locals(w));
      x(0) = s.channels.vy ? s.vy_mps[i] : 0.0;
      x(1) = s.r_radps[i];
      l.push_back(x);
    }
    return l;
  }
  const Window& window(int w) const { return windows_[w]; }
  double scale(int c) const { return scale_[c]; }

 private:
  static constexpr std::array<double, 3> kScaleFloor = {1e-6, 1e-5, 1e-6};
  const LogChannels& channelsOf(int w) const { return segments_[windows_[w].segment].channels; }
  int rowsOf(int w) const { return windows_[w].end - windows_[w].begin; }
  int channelCount(int w) const { return 1 + (channelsOf(w).ay ? 1 : 0) + (channelsOf(w).vy ? 1 : 0); }
  /// The channel of residual i of window w (per row: r, then a_y and v_y where logged).
  int channelOf(int w, int i) const {
    const int c = i % channelCount(w);
    if (c == 0) return kR;
    return c == 1 && channelsOf(w).ay ? kAy : kVy;
  }
  /// Predicts window w and calls f(i, channel, predicted - logged) for each residual i; false
  /// when the prediction diverges.
  template <class F>
  bool forEachError(int w, const Eigen::VectorXd& theta, const Eigen::VectorXd& local, const F& f) const {
    thread_local WindowPrediction p;
    const Segment& s = segments_[windows_[w].segment];
    predictWindow(withTheta(base_, theta), s, windows_[w], local(0), local(1), p);
    if (!p.finite) return false;
    int i = 0;
    for (int k = 0; k < rowsOf(w); ++k) {
      const int row = windows_[w].begin + k;
      f(i++, kR, p.r_radps[k] - s.r_radps[row]);
      if (s.channels.ay) f(i++, kAy, p.ay_mps2[k] - s.ay_mps2[row]);
      if (s.channels.vy) f(i++, kVy, p.vy_mps[k] + local(2) - s.vy_mps[row]);
    }
    return true;
  }

  const model::VehicleParams& base_;
  const std::vector<Segment>& segments_;
  std::vector<Window> windows_;
  std::vector<Eigen::VectorXd> root_weights_;
  std::array<double, 3> scale_ = {0.02, 0.3, 0.1};  // first pass only; then re-estimated
};

struct LateralResult {
  BlockLmResult lm;
  std::array<bool, kNtheta> held{};
  Eigen::VectorXd ci95_half = Eigen::VectorXd::Zero(kNtheta);
};

LateralResult fitLateral(LateralProblem& problem, const model::VehicleParams& base, const FitSettings& settings) {
  const Eigen::VectorXd theta_base = thetaOf(base);
  const Eigen::VectorXd lo = thetaLower(), hi = thetaUpper();
  BlockLmSettings lm_settings;
  lm_settings.threads = settings.threads;
  LateralResult out;
  Eigen::VectorXd theta = theta_base;
  std::vector<Eigen::VectorXd> locals = problem.initialLocals();
  for (std::size_t round = 0; round <= kGroups.size(); ++round) {  // each round holds one more group at most
    Eigen::VectorXd lo_round = lo, hi_round = hi;
    for (int i = 0; i < kNtheta; ++i)
      if (out.held[i]) lo_round(i) = hi_round(i) = theta(i) = theta_base(i);
    for (int pass = 0; pass < settings.reweighting_passes; ++pass) {
      out.lm = solveBlockLeastSquares(problem, theta, locals, lo_round, hi_round, lm_settings);
      if (!out.lm.ok()) return out;
      theta = out.lm.theta;
      locals = out.lm.locals;
      if (pass + 1 < settings.reweighting_passes) problem.reweight(theta, locals, settings.huber_k);
    }
    const double t = studentT975(problem.blocks() - 1);
    for (int i = 0; i < kNtheta; ++i) out.ci95_half(i) = t * std::sqrt(std::max(out.lm.covariance_blocks(i, i), 0.0));
    bool changed = false;
    for (const std::vector<int>& group : kGroups) {
      bool uninformed = false;
      for (int i : group)
        uninformed = uninformed || (!out.held[i] && !(out.ci95_half(i) < settings.max_relative_ci95 * std::abs(theta(i))));
      if (!uninformed) continue;
      for (int i : group) out.held[i] = true;
      changed = true;
    }
    if (!changed) break;
  }
  return out;
}

struct LinearFit {
  bool ok = false;
  Eigen::Vector2d value = Eigen::Vector2d::Zero(), ci95_half = Eigen::Vector2d::Zero();
  std::vector<int> rows_by_log;        ///< rows used, per log
  std::vector<double> sum2_by_log;     ///< their squared residuals [N^2]
};

/// A straight row of the resistance fit: -(C_r0 + C_d x1) = y, in its cluster and log.
struct ResistanceRow {
  double x1, y;
  int cluster, log;
};

/// The rows with a_x on the straights above the fit's speed (idle only, or all), v_x shifted by
/// vx_shift_mps + vx_lead_s a_x; clusters of kLongitudinalCluster_s numbered from 0 (`cluster`:
/// the last one's), and the range [v_lo, v_hi] of their logged speeds.
std::vector<ResistanceRow> resistanceRows(const model::VehicleParams& p, const std::vector<Segment>& segments,
                                          bool idle_only, double vx_shift_mps, double vx_lead_s, int& cluster,
                                          double& v_lo, double& v_hi) {
  std::vector<ResistanceRow> rows;
  const double idle_n = 0.01 * p.fm_max_n;
  for (const Segment& s : segments) {
    if (!s.channels.ax) continue;
    double cluster_start = -1e300;
    for (int i = 0; i < s.size(); ++i) {
      if (s.vx_mps[i] < kFitSpeedMin_mps || std::abs(s.delta_rad[i]) > kStraight_rad) continue;
      if (idle_only && std::abs(s.fm_n[i]) > idle_n) continue;
      if (s.t_s[i] - cluster_start > kLongitudinalCluster_s) {
        cluster_start = s.t_s[i];
        ++cluster;
      }
      const double vx = s.vx_mps[i] + vx_shift_mps + vx_lead_s * s.ax_mps2[i];
      model::State x = model::State::Zero();
      x(X::kVx) = vx;
      x(X::kVy) = s.channels.vy ? s.vy_mps[i] : 0.0;
      x(X::kR) = s.r_radps[i];
      x(X::kDelta) = s.delta_rad[i];
      const model::TyreForcesT<double> f = model::tyreForces(p, x);
      rows.push_back({vx * vx,
                      p.mass_kg * s.ax_mps2[i] - s.fm_n[i] * (1.0 + std::cos(s.delta_rad[i])) +
                          f.fy_front_n * std::sin(s.delta_rad[i]),
                      cluster, s.log});
      v_lo = std::min(v_lo, s.vx_mps[i]);
      v_hi = std::max(v_hi, s.vx_mps[i]);
    }
  }
  return rows;
}

/// Iteratively reweighted least squares of the rows (three passes, Huber weights w from the
/// robust spread): beta = (C_r0, C_d) and the inverse of the last weighted normal matrix.
void huberReweightedFit(const std::vector<ResistanceRow>& rows, double huber_k, std::vector<double>& w,
                        Eigen::Vector2d& beta, Eigen::Matrix2d& ata_inv) {
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
    Eigen::Vector2d atb = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Eigen::Vector2d a(-1.0, -rows[i].x1);
      ata += w[i] * a * a.transpose();
      atb += w[i] * a * rows[i].y;
    }
    ata_inv = ata.inverse();
    beta = ata_inv * atb;
    std::vector<double> abs_e;
    for (const ResistanceRow& r : rows) abs_e.push_back(std::abs(r.y + beta(0) + beta(1) * r.x1));
    const double scale = std::max(kRobustSpread * median(abs_e), 1e-9);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double rw = huberRootWeight(abs_e[i], scale, huber_k);
      w[i] = rw * rw;
    }
  }
}

/// -(C_r0 + C_d v^2) = m a_x - F_M (1 + cos delta) + F_yF sin delta on the straight rows (idle
/// only, or all), Huber-weighted; ci95 per 1 s cluster of rows.
LinearFit fitResistances(const model::VehicleParams& p, const std::vector<Segment>& segments, int logs,
                         bool idle_only, double huber_k, double vx_shift_mps = 0.0, double vx_lead_s = 0.0) {
  double v_lo = 1e9, v_hi = -1e9;
  int cluster = -1;
  const std::vector<ResistanceRow> rows =
      resistanceRows(p, segments, idle_only, vx_shift_mps, vx_lead_s, cluster, v_lo, v_hi);
  LinearFit out;
  out.rows_by_log.assign(logs, 0);
  out.sum2_by_log.assign(logs, 0.0);
  if (rows.size() < 20 || v_hi - v_lo < 3.0 || cluster < 2) return out;
  std::vector<double> w(rows.size(), 1.0);
  Eigen::Vector2d beta = Eigen::Vector2d::Zero();
  Eigen::Matrix2d ata_inv;
  huberReweightedFit(rows, huber_k, w, beta, ata_inv);
  std::vector<Eigen::Vector2d> score(cluster + 1, Eigen::Vector2d::Zero());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Eigen::Vector2d a(-1.0, -rows[i].x1);
    const double e = rows[i].y - a.dot(beta);
    score[rows[i].cluster] += w[i] * a * e;
    ++out.rows_by_log[rows[i].log];
    out.sum2_by_log[rows[i].log] += e * e;
  }
  Eigen::Matrix2d meat = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& g : score) meat += g * g.transpose();
  const double g_count = cluster + 1;
  const Eigen::Matrix2d cov = ata_inv * meat * ata_inv * (g_count / (g_count - 1.0));
  if (!beta.allFinite() || !cov.allFinite()) return out;
  const double t = studentT975(cluster);
  out.ok = true;
  out.value = beta;
  out.ci95_half << t * std::sqrt(std::max(cov(0, 0), 0.0)), t * std::sqrt(std::max(cov(1, 1), 0.0));
  return out;
}

/// Step 1's estimates into fit.parameters: each lateral parameter identified with its
/// interval, or the reason it is not.
void addLateralEstimates(const LateralResult& lateral, const Eigen::VectorXd& theta, int windows,
                         const FitSettings& settings, ModelFit& fit) {
  const bool lateral_ok = lateral.lm.ok();
  const Eigen::VectorXd lo = thetaLower(), hi = thetaUpper();
  for (int i = 0; i < kNtheta; ++i) {
    ParameterEstimate e{kNames[i], unitOf(kNames[i]), theta(i), 0.0, lateral_ok && !lateral.held[i], false, ""};
    if (e.identified) {
      e.ci95_half = lateral.ci95_half(i);
      e.at_bound = theta(i) <= lo(i) || theta(i) >= hi(i);
    } else if (windows < 2) {
      e.reason = "no laterally excited stretch above 3.5 m/s in the logs";
    } else if (!lateral_ok) {
      e.reason = std::string("the lateral fit failed (") + toString(lateral.lm.status) + ")";
    } else {
      e.reason = uninformedReason(settings.max_relative_ci95);
    }
    fit.parameters.push_back(e);
  }
}

/// Widens the resistances' intervals by the v_x estimate's systematic errors. They (an offset,
/// and a lag that shifts it by lag * a_x through a coast-down) move both resistances alike on
/// every row, so no spread of the residuals shows them: each enters the interval as the fit's
/// sensitivity to an error of the stated size.
void addSystematicErrors(LinearFit& res, const model::VehicleParams& p, const std::vector<Segment>& segments,
                         int n_logs, bool idle_only, const FitSettings& settings) {
  const double dv = settings.vx_systematic_mps, lag = settings.vx_lag_systematic_s;
  const std::array<LinearFit, 4> shifted = {
      fitResistances(p, segments, n_logs, idle_only, settings.huber_k, dv, 0.0),
      fitResistances(p, segments, n_logs, idle_only, settings.huber_k, -dv, 0.0),
      fitResistances(p, segments, n_logs, idle_only, settings.huber_k, 0.0, lag),
      fitResistances(p, segments, n_logs, idle_only, settings.huber_k, 0.0, -lag)};
  for (int i = 0; i < 2; ++i) {
    double half = res.ci95_half(i);
    for (int k = 0; k < 4; k += 2)
      if (shifted[k].ok && shifted[k + 1].ok)
        half = std::hypot(half, kNormal975 * 0.5 * std::abs(shifted[k].value(i) - shifted[k + 1].value(i)));
    res.ci95_half(i) = half;
  }
}

/// Step 2's estimates: drag and rolling resistance identified, or `base`'s values and the
/// reason.
std::array<ParameterEstimate, 2> resistanceEstimates(const LinearFit& res, bool res_ok, bool have_ax,
                                                     const model::VehicleParams& base, const FitSettings& settings) {
  std::array<ParameterEstimate, 2> resist = {
      ParameterEstimate{"aero.drag_coeff_ns2pm2", "N s^2/m^2", base.drag_coeff_ns2pm2, 0.0, false, false, ""},
      ParameterEstimate{"aero.rolling_resistance_n", "N", base.rolling_resistance_n, 0.0, false, false, ""}};
  for (int k = 0; k < 2; ++k) {
    const int i = k == 0 ? 1 : 0;  // value(0) = C_r0, value(1) = C_d
    ParameterEstimate& e = resist[k];
    if (!have_ax) {
      e.reason = "the logs have no a_x signal";
    } else if (!res_ok) {
      e.reason = "too few straight rows, or less than 3 m/s of speed range, to tell drag from rolling resistance";
    } else if (!(res.ci95_half(i) < settings.max_relative_ci95 * std::abs(res.value(i)))) {
      e.reason = uninformedReason(settings.max_relative_ci95);
    } else {
      e.identified = true;
      e.value = res.value(i);
      e.ci95_half = res.ci95_half(i);
    }
  }
  return resist;
}

/// Prediction errors of the fitted model per log: lateral in its windows, longitudinal on the
/// resistance fit's rows.
std::vector<FitResidual> predictionResiduals(const std::vector<DriveLog>& logs, const std::vector<Segment>& segments,
                                             const LateralProblem& problem, const LateralResult& lateral,
                                             const Eigen::VectorXd& theta, const LinearFit& res) {
  std::vector<std::array<double, 3>> sum2(logs.size(), {0.0, 0.0, 0.0});
  std::vector<int> rows(logs.size(), 0);
  for (int w = 0; lateral.lm.ok() && w < problem.blocks(); ++w) {
    const int log = segments[problem.window(w).segment].log;
    problem.errorSums(w, theta, lateral.lm.locals[w], sum2[log], rows[log]);
  }
  std::vector<FitResidual> residuals;
  for (std::size_t k = 0; k < logs.size(); ++k) {
    FitResidual r;
    r.source = logs[k].name;
    r.lateral_rows = rows[k];
    if (rows[k] > 0) {
      r.r_rms_radps = std::sqrt(sum2[k][LateralProblem::kR] / rows[k]);
      r.ay_rms_mps2 = std::sqrt(sum2[k][LateralProblem::kAy] / rows[k]);
      r.vy_rms_mps = std::sqrt(sum2[k][LateralProblem::kVy] / rows[k]);
    }
    if (res.ok && res.rows_by_log[k] > 0) {
      r.longitudinal_rows = res.rows_by_log[k];
      r.longitudinal_rms_n = std::sqrt(res.sum2_by_log[k] / res.rows_by_log[k]);
    }
    residuals.push_back(r);
  }
  return residuals;
}

}  // namespace

ModelFit fitPlanningModel(const std::vector<DriveLog>& logs, const model::VehicleParams& base,
                          const FitSettings& settings) {
  ModelFit fit;
  fit.params = base;
  const std::vector<Segment> segments = fitSegments(logs);
  LateralProblem problem(base, segments, lateralWindows(segments, base, settings.window_s));
  fit.windows = problem.blocks();

  // 1. Tyres, lift and yaw inertia.
  LateralResult lateral;
  if (problem.blocks() >= 2) lateral = fitLateral(problem, base, settings);
  fit.lm_status = problem.blocks() >= 2 ? lateral.lm.status : LmStatus::kTooFewResiduals;
  fit.lm_iterations = lateral.lm.iterations;
  const Eigen::VectorXd theta = lateral.lm.ok() ? lateral.lm.theta : thetaOf(base);
  fit.params = withTheta(base, theta);
  fit.r_scale_radps = problem.scale(LateralProblem::kR);
  fit.ay_scale_mps2 = problem.scale(LateralProblem::kAy);
  fit.vy_scale_mps = problem.scale(LateralProblem::kVy);
  addLateralEstimates(lateral, theta, problem.blocks(), settings, fit);

  // 2. Resistances.
  bool have_ax = false;
  for (const DriveLog& l : logs) have_ax = have_ax || l.channels.ax;
  const int n_logs = static_cast<int>(logs.size());
  bool idle_only = true;
  LinearFit res = fitResistances(fit.params, segments, n_logs, idle_only, settings.huber_k);
  if (!res.ok) res = fitResistances(fit.params, segments, n_logs, idle_only = false, settings.huber_k);
  const bool res_ok = res.ok && res.value(0) >= 0.0 && res.value(1) >= 0.0;
  if (res_ok) addSystematicErrors(res, fit.params, segments, n_logs, idle_only, settings);
  const std::array<ParameterEstimate, 2> resist = resistanceEstimates(res, res_ok, have_ax, base, settings);
  fit.params.drag_coeff_ns2pm2 = resist[0].value;
  fit.params.rolling_resistance_n = resist[1].value;
  fit.parameters.push_back(resist[0]);
  fit.parameters.push_back(resist[1]);

  fit.residuals = predictionResiduals(logs, segments, problem, lateral, theta, res);
  return fit;
}

}  // namespace codrive::identify
