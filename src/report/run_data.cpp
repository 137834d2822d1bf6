#include "report/run_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/angles.hpp"
#include "core/error.hpp"
#include "report/csv_table.hpp"
#include "report/downsample.hpp"
#include "report/json_input.hpp"

namespace codrive::report {

using core::kRadToDeg;

namespace {

using Kind = nlohmann::json::value_t;
constexpr double kGravity_mps2 = 9.81;

// what the page draws: enough for the eye, light enough for a 10-lap run
constexpr double kTraceStep_m = 1.0;         // each lap over s
constexpr double kBestLapLineStep_m = 0.5;   // the best lap's line on the map
constexpr std::size_t kCloudStride = 10;     // g-g cloud at 20 Hz ...
constexpr std::size_t kCloudMax = 5000;      // ... and at most this many points
constexpr double kCloudMinSpeed_mps = 3.0;   // below, the launch's wheel spin is not cornering
constexpr std::size_t kReplayStride = 20;    // replay at 10 Hz (the page interpolates) ...
constexpr std::size_t kReplayMax = 6000;     // ... and at most this many samples
constexpr double kMpcBin_s = 0.25;           // MPC step times: the slowest step per bin
constexpr std::size_t kMpcBinsMax = 1000;
constexpr double kMpcHistogramBin_ms = 0.5;

// What a team plots from its logs (speed along the track, inputs, g-g) comes from the measured
// columns; where the car was on the map, drawn against the real edges, from the truth (true_),
// or from x_m, y_m, psi_rad in a log of an earlier release, which held the truth there.
const std::vector<std::string> kLogColumns = {
    "t_s",      "lap",       "x_m",          "y_m",          "psi_rad",      "vx_mps",       "ax_mps2",       "ay_mps2",
    "s_m",      "delta_rad", "torque_fl_nm", "torque_fr_nm", "torque_rl_nm", "torque_rr_nm", "yaw_moment_nm", "emergency"};

/// The column of the car's true pose on the map: `true_NAME`, else NAME.
const std::vector<double>& poseColumn(const CsvTable& log, const std::string& name) {
  return log.column(log.has("true_" + name) ? "true_" + name : name);
}

struct LapRows {
  int lap;
  std::size_t begin, end;
};

/// The rows of each lap (consecutive in the log), without the leading rows of a lap still
/// behind the start line (s just below the lap length).
std::vector<LapRows> lapRows(const CsvTable& log, double length_m) {
  const std::vector<double>& lap = log.column("lap");
  const std::vector<double>& s = log.column("s_m");
  std::vector<LapRows> laps;
  for (std::size_t i = 0; i < log.rows();) {
    std::size_t j = i;
    while (j < log.rows() && lap[j] == lap[i]) ++j;
    std::size_t b = i;
    while (b < j && s[b] > 0.5 * length_m) ++b;
    laps.push_back({static_cast<int>(lap[i]), b < j ? b : i, j});
    i = j;
  }
  return laps;
}

int bestFlyingLap(const nlohmann::json& laps) {
  int best = 0;
  double t = 0.0;
  for (const nlohmann::json& l : laps)
    if (l["lap"].get<int>() >= 2 && (best == 0 || l["time_s"].get<double>() < t)) t = l["time_s"], best = l["lap"];
  if (best == 0 && !laps.empty()) best = laps.front()["lap"];  // one lap: lap 1 from standstill
  return best;
}

nlohmann::json summaryPart(const nlohmann::json& s) {
  nlohmann::json out = nlohmann::json::object();
  for (const char* key : {"best_lap_s", "mean_lap_s", "completed", "failure", "left_track", "max_abs_n_excess_m",
                          "tro_lap_time_s", "mpc", "emergency", "sim_time_s", "wall_time_s", "realtime_factor",
                          "max_ay_mps2", "max_ax_mps2", "min_ax_mps2", "mpc_delay_mode", "delays_s", "track", "scoring", "map"})
    if (s.contains(key)) out[key] = s[key];
  return out;
}

/// Peak grip of the plant's tyres at speed v: four equally loaded wheels, downforce C_l v^2, the
/// friction falling with load by the load sensitivity. Null when the plant is not the car.
nlohmann::json frictionLimit(const nlohmann::json& plant, double top_speed_mps) {
  try {
    const double m = plant.at("chassis").at("mass_kg");
    const double cl = plant.at("aero").at("lift_coeff_ns2pm2");
    const nlohmann::json& tyre = plant.at("tyre");
    const double d = tyre.at("lateral").at("d_1");
    const double fz0 = tyre.at("nominal_load_n");
    const double ls = tyre.at("load_sensitivity_1");
    nlohmann::json j{{"v_mps", nlohmann::json::array()}, {"a_mps2", nlohmann::json::array()}};
    const double v_hi = std::max(10.0, 5.0 * std::floor(top_speed_mps / 5.0));
    for (double v : {10.0, v_hi}) {
      if (!j["v_mps"].empty() && v <= j["v_mps"].back().get<double>()) continue;
      const double fz = (m * kGravity_mps2 + cl * v * v) / 4.0;
      const double mu = d * (1.0 + ls * (fz - fz0) / fz0);
      j["v_mps"].push_back(v);
      j["a_mps2"].push_back(rounded(4.0 * mu * fz / m, 2));
    }
    return j;
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

nlohmann::json mpcData(const std::string& path) {
  const CsvTable t = readCsvTable(path, {"t_s", "solve_ms", "ok"});
  const std::vector<double>& ts = t.column("t_s");
  const std::vector<double>& ms = t.column("solve_ms");
  const std::vector<double>& ok = t.column("ok");
  const std::size_t n = t.rows();
  std::vector<double> dt;
  for (std::size_t i = 1; i < n; ++i) dt.push_back(ts[i] - ts[i - 1]);
  double period_ms = 25.0;
  if (!dt.empty()) {
    std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
    period_ms = rounded(1e3 * dt[dt.size() / 2], 3);
  }
  nlohmann::json j{{"steps", n}, {"period_ms", period_ms}, {"failures", 0}, {"over_budget", 0}};
  if (n == 0) return j;
  const double span = ts.back() - ts.front();
  const double bin_s = std::max(kMpcBin_s, span / kMpcBinsMax);
  nlohmann::json bt = nlohmann::json::array(), bmax = nlohmann::json::array();
  double max_ms = 0.0;
  int failures = 0, over = 0;
  for (std::size_t i = 0; i < n;) {
    const double start = ts.front() + bin_s * std::floor((ts[i] - ts.front()) / bin_s);
    double worst = 0.0;
    do {  // at least one step per bin, whatever the rounding of start
      worst = std::max(worst, ms[i]);
      failures += ok[i] == 0.0;
      over += ms[i] > period_ms;
      ++i;
    } while (i < n && ts[i] < start + bin_s);
    bt.push_back(rounded(start, 2));
    bmax.push_back(rounded(worst, 3));
    max_ms = std::max(max_ms, worst);
  }
  // the last bin holds every slower step
  const std::size_t bins = std::min<std::size_t>(
      400, static_cast<std::size_t>(std::ceil(std::max(max_ms, 1.2 * period_ms) / kMpcHistogramBin_ms)));
  std::vector<int> counts(bins + 1, 0);
  for (double v : ms)
    if (std::isfinite(v)) ++counts[std::min(bins, static_cast<std::size_t>(std::max(0.0, v) / kMpcHistogramBin_ms))];
  j["failures"] = failures;
  j["over_budget"] = over;
  j["bin_s"] = rounded(bin_s, 3);
  j["t_s"] = bt;
  j["max_ms"] = bmax;
  j["histogram"] = {{"width_ms", kMpcHistogramBin_ms}, {"counts", counts}};
  return j;
}

/// The laps of summary.json as the page lists them.
nlohmann::json lapList(const nlohmann::json& summary, const std::string& summary_path) {
  nlohmann::json laps = nlohmann::json::array();
  const nlohmann::json& lap_list = member(summary, "laps", Kind::array, summary_path);
  for (std::size_t i = 0; i < lap_list.size(); ++i) {
    const std::string where = "laps[" + std::to_string(i) + "]";
    laps.push_back({{"lap", member(lap_list[i], "lap", Kind::number_integer, summary_path, where)},
                    {"time_s", member(lap_list[i], "time_s", Kind::number_float, summary_path, where)},
                    {"left_track", lap_list[i].value("left_track", false)},
                    {"max_excess_m", lap_list[i].value("max_abs_n_excess_m", 0.0)}});
  }
  return laps;
}

/// The four wheels' torques summed, row by row.
std::vector<double> wheelTorqueSum(const CsvTable& log) {
  std::vector<double> torque(log.rows());
  for (std::size_t i = 0; i < log.rows(); ++i)
    torque[i] = log.column("torque_fl_nm")[i] + log.column("torque_fr_nm")[i] + log.column("torque_rl_nm")[i] +
                log.column("torque_rr_nm")[i];
  return torque;
}

/// j's traces (each lap over s) and line (the best lap's on the map, or the longest stretch when
/// no lap is whole); laps up to `whole_laps` are complete.
void addLapTraces(nlohmann::json& j, const CsvTable& log, const std::vector<double>& torque, int best,
                  std::size_t whole_laps) {
  const std::vector<double>& s = log.column("s_m");
  const std::vector<double>& vx = log.column("vx_mps");
  const double length_m = std::max(1.0, *std::max_element(s.begin(), s.end()));
  const std::vector<LapRows> lap_rows = lapRows(log, length_m);
  const LapRows* line_lap = &lap_rows.front();
  for (const LapRows& l : lap_rows) {
    if (l.lap == best || (best == 0 && l.end - l.begin > line_lap->end - line_lap->begin)) line_lap = &l;
    // each value the mean over its metre: the 200 Hz torques and yaw moment would alias
    const std::vector<std::size_t> rows = everyDistance(s, l.begin, l.end, kTraceStep_m);
    j["traces"].push_back({{"lap", l.lap},
                           {"complete", l.lap <= static_cast<int>(whole_laps)},
                           {"s_m", pick(s, rows, 1)},
                           {"vx_mps", pickMean(vx, rows, l.end, 2)},
                           {"delta_deg", pickMean(log.column("delta_rad"), rows, l.end, 2, kRadToDeg)},
                           {"mtv_nm", pickMean(log.column("yaw_moment_nm"), rows, l.end, 0)},
                           {"torque_nm", pickMean(torque, rows, l.end, 0)}});
  }
  const std::vector<std::size_t> line = everyDistance(s, line_lap->begin, line_lap->end, kBestLapLineStep_m);
  j["line"] = {{"lap", line_lap->lap},
               {"x_m", pick(poseColumn(log, "x_m"), line, 2)},
               {"y_m", pick(poseColumn(log, "y_m"), line, 2)},
               {"vx_mps", pick(vx, line, 2)}};
}

/// The g-g cloud: the accelerations of the rows above kCloudMinSpeed_mps, thinned.
nlohmann::json ggCloud(const CsvTable& log) {
  const std::vector<double>& vx = log.column("vx_mps");
  std::vector<std::size_t> moving;
  for (std::size_t i = 0; i < log.rows(); ++i)
    if (vx[i] > kCloudMinSpeed_mps) moving.push_back(i);
  std::vector<std::size_t> cloud;
  for (std::size_t k : everyNth(0, moving.size(), kCloudStride, kCloudMax)) cloud.push_back(moving[k]);
  return {{"ax_mps2", pick(log.column("ax_mps2"), cloud, 2)}, {"ay_mps2", pick(log.column("ay_mps2"), cloud, 2)}};
}

/// The replay's samples of the whole run.
nlohmann::json replayData(const CsvTable& log, const std::vector<double>& torque) {
  const std::vector<std::size_t> rows = everyNth(0, log.rows(), kReplayStride, kReplayMax);
  return {{"t_s", pick(log.column("t_s"), rows, 3)},
          {"lap", pick(log.column("lap"), rows, 0)},
          {"x_m", pick(poseColumn(log, "x_m"), rows, 2)},
          {"y_m", pick(poseColumn(log, "y_m"), rows, 2)},
          {"psi_deg", pick(poseColumn(log, "psi_rad"), rows, 1, kRadToDeg)},
          {"vx_mps", pick(log.column("vx_mps"), rows, 2)},
          {"delta_deg", pick(log.column("delta_rad"), rows, 2, kRadToDeg)},
          {"torque_nm", pick(torque, rows, 0)},
          {"mtv_nm", pick(log.column("yaw_moment_nm"), rows, 0)},
          {"emergency", pick(log.column("emergency"), rows, 0)}};
}

}  // namespace

nlohmann::json runData(const std::string& dir) {
  const std::string summary_path = dir + "/summary.json";
  const nlohmann::json summary = readJsonFile(summary_path);
  const std::string name = member(summary, "stack", Kind::string, summary_path).get<std::string>();
  const nlohmann::json laps = lapList(summary, summary_path);
  const int best = bestFlyingLap(laps);
  double wheel_radius_m = 0.0;
  if (summary.contains("plant") && summary["plant"].contains("wheels"))
    wheel_radius_m = summary["plant"]["wheels"].value("radius_m", 0.0);
  nlohmann::json j{{"name", name},
                   {"summary", summaryPart(summary)},
                   {"laps", laps},
                   {"best_lap", best},
                   {"wheel_radius_m", wheel_radius_m},
                   {"traces", nlohmann::json::array()},
                   {"line", nullptr},
                   {"gg", nullptr},
                   {"replay", nullptr},
                   {"mpc", nullptr},
                   {"friction", nullptr}};
  if (std::filesystem::exists(dir + "/mpc_steps.csv")) j["mpc"] = mpcData(dir + "/mpc_steps.csv");
  if (!std::filesystem::exists(dir + "/log.csv")) return j;

  const CsvTable log = readCsvTable(dir + "/log.csv", kLogColumns);
  if (log.rows() == 0) return j;
  const std::vector<double> torque = wheelTorqueSum(log);
  addLapTraces(j, log, torque, best, laps.size());
  j["gg"] = ggCloud(log);
  if (summary.contains("plant")) {
    const std::vector<double>& vx = log.column("vx_mps");
    j["friction"] = frictionLimit(summary["plant"], *std::max_element(vx.begin(), vx.end()));
  }
  j["replay"] = replayData(log, torque);
  return j;
}

}  // namespace codrive::report
