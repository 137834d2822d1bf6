#include "identify/log_csv.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "identify/fit_segments.hpp"
#include "track/text_input.hpp"

namespace codrive::identify {
namespace {

constexpr double kSteeringExcitation_rad = 0.02;
constexpr double kSpeedExcitation_mps = 3.0;
constexpr double kMaxTime_s = 1e10;  // absolute UNIX times in seconds fit

/// The largest magnitude each signal can have on a car, in codrive's units, and its unit.
struct Range {
  double max_abs;
  const char* unit;
};
const std::map<std::string, Range>& physicalRanges() {
  static const std::map<std::string, Range> ranges = {
      {"vx_mps", {150.0, "m/s"}},      {"vy_mps", {50.0, "m/s"}},        {"r_radps", {10.0, "rad/s"}},
      {"ax_mps2", {100.0, "m/s^2"}},   {"ay_mps2", {100.0, "m/s^2"}},    {"delta_rad", {1.2, "rad"}},
      {"torque_fl_nm", {1e4, "N m"}},  {"torque_fr_nm", {1e4, "N m"}},   {"torque_rl_nm", {1e4, "N m"}},
      {"torque_rr_nm", {1e4, "N m"}},  {"fm_n", {1e6, "N"}},             {"mtv_nm", {1e6, "N m"}},
  };
  return ranges;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// Where each mapped signal stands in the header.
class HeaderColumns {
 public:
  HeaderColumns(const std::vector<std::string>& names, const ColumnMap& map) : map_(map) {
    for (std::size_t i = 0; i < names.size(); ++i) index_.emplace(track::trim(names[i]), static_cast<int>(i));
  }
  bool has(const std::string& signal) const { return index_.count(map_.source(signal).column) > 0; }
  int index(const std::string& signal) const { return index_.at(map_.source(signal).column); }
  std::string column(const std::string& signal) const {
    const std::string c = map_.source(signal).column;
    return c == signal ? "'" + c + "'" : "'" + c + "' (" + signal + ")";
  }
  double scale(const std::string& signal) const { return map_.source(signal).scale; }

 private:
  const ColumnMap& map_;
  std::map<std::string, int> index_;
};

/// Which of the optional columns a log has.
struct LogLayout {
  LogChannels channels;
  bool torques = false;  ///< the four commanded wheel torques (else fm_n)
  bool stamp = false;    ///< t_est_s
  bool mtv = false;      ///< mtv_nm
};

/// The header's layout; InputError when it lacks a column every log needs.
LogLayout requireColumns(const HeaderColumns& cols, const std::string& path, int header_line,
                         const std::string& map_note) {
  for (const char* c : {"t_s", "vx_mps", "r_radps", "delta_rad"})
    if (!cols.has(c))
      throw InputError(path, header_line, "missing column " + cols.column(c) + map_note +
                                              ": a log needs t_s, vx_mps, r_radps, delta_rad, vy_mps or ay_mps2, and "
                                              "the torque_*_nm columns or fm_n");
  const char* torque_names[] = {"torque_fl_nm", "torque_fr_nm", "torque_rl_nm", "torque_rr_nm"};
  LogLayout layout;
  layout.torques =
      std::all_of(std::begin(torque_names), std::end(torque_names), [&](const char* c) { return cols.has(c); });
  if (!layout.torques && !cols.has("fm_n")) {
    std::string missing;
    for (const char* c : torque_names)
      if (!cols.has(c)) missing = cols.column(c);
    throw InputError(path, header_line, "missing column " + missing + map_note +
                                            ": needs the commanded torque_fl_nm, torque_fr_nm, torque_rl_nm, "
                                            "torque_rr_nm, or fm_n");
  }
  layout.channels.vy = cols.has("vy_mps");
  layout.channels.ay = cols.has("ay_mps2");
  layout.channels.ax = cols.has("ax_mps2");
  if (!layout.channels.vy && !layout.channels.ay)
    throw InputError(path, header_line, "missing columns " + cols.column("vy_mps") + " and " + cols.column("ay_mps2") +
                                            map_note + ": the lateral dynamics need at least one of them");
  layout.stamp = cols.has("t_est_s");
  layout.mtv = cols.has("mtv_nm");
  return layout;
}

/// The value of `signal` in a row's cells, in codrive's units; InputError when the row is short
/// or the value beyond the signal's physical range.
double cellValue(const HeaderColumns& cols, const std::vector<std::string>& cells, const std::string& signal,
                 const std::string& path, int line) {
  const int i = cols.index(signal);
  if (i >= static_cast<int>(cells.size()))
    throw InputError(path, line, "row has " + std::to_string(cells.size()) + " cells, column " +
                                     cols.column(signal) + " is number " + std::to_string(i + 1));
  const double v = cols.scale(signal) * track::parseNumber(cells[i], path, line, cols.column(signal), 1e300);
  const auto range = physicalRanges().find(signal);
  const double max_abs = range == physicalRanges().end() ? kMaxTime_s : range->second.max_abs;
  if (std::abs(v) > max_abs) {
    const char* unit = range == physicalRanges().end() ? "s" : range->second.unit;
    throw InputError(path, line, "column " + cols.column(signal) + ": " + number(v) + " " + unit +
                                     " is beyond what a car can have (|value| <= " + number(max_abs) + " " + unit +
                                     "); logged in other units? map them with --columns");
  }
  return v;
}

/// The sample of one data row.
LogSample rowSample(const HeaderColumns& cols, const LogLayout& layout, const TorqueConversion& conversion,
                    const std::vector<std::string>& cells, const std::string& path, int line) {
  const auto value = [&](const std::string& signal) { return cellValue(cols, cells, signal, path, line); };
  LogSample s;
  s.line = line;
  s.clock_s = value("t_s");
  s.t_s = layout.stamp ? value("t_est_s") : s.clock_s;
  s.vx_mps = value("vx_mps");
  s.vy_mps = layout.channels.vy ? value("vy_mps") : 0.0;
  s.r_radps = value("r_radps");
  s.ax_mps2 = layout.channels.ax ? value("ax_mps2") : 0.0;
  s.ay_mps2 = layout.channels.ay ? value("ay_mps2") : 0.0;
  s.delta_rad = value("delta_rad");
  if (layout.torques) {
    const WheelArray t{value("torque_fl_nm"), value("torque_fr_nm"), value("torque_rl_nm"), value("torque_rr_nm")};
    s.fm_n = conversion.motorForce_n(t);
    s.mtv_nm = conversion.yawMoment_nm(t);
  } else {
    s.fm_n = value("fm_n");
    s.mtv_nm = layout.mtv ? value("mtv_nm") : 0.0;
  }
  return s;
}

/// Adds s to the last recording, or to a new one when time restarts and the column map splits
/// there; a row that repeats the estimate's stamp holds no new measurement and is dropped.
/// InputError when time repeats, or goes back without the split.
void addSample(std::vector<DriveLog>& logs, const LogSample& s, const HeaderColumns& cols, const LogLayout& layout,
               bool split_time_restarts, const std::string& path) {
  const int line = s.line;
  const DriveLog& log = logs.back();
  if (!log.rows.empty()) {
    const LogSample& prev = log.rows.back();
    if (s.clock_s == prev.clock_s)
      throw InputError(path, line, "column " + cols.column("t_s") + ": time " + number(s.clock_s) +
                                       " s repeats the previous row's (duplicated stamp)");
    if (s.clock_s < prev.clock_s) {
      if (!split_time_restarts)
        throw InputError(path, line, "column " + cols.column("t_s") + ": time goes back from " +
                                         number(prev.clock_s) + " to " + number(s.clock_s) +
                                         " s; a recording restart? give each recording its own --log, or set "
                                         "time_restarts: split in a column map (--columns)");
      DriveLog next;
      next.name = path + "#" + std::to_string(logs.size() + 1);
      next.channels = layout.channels;
      logs.push_back(next);
    } else if (layout.stamp && s.t_s < prev.t_s) {
      throw InputError(path, line, "column " + cols.column("t_est_s") + ": the estimate's stamp goes back from " +
                                       number(prev.t_s) + " to " + number(s.t_s) + " s");
    } else if (layout.stamp && s.t_s == prev.t_s) {
      return;  // the same estimate logged again: no new measurement
    }
  }
  logs.back().rows.push_back(s);
}

/// InputError when a recording holds fewer than kMinLogRows rows.
void checkLogLengths(const std::vector<DriveLog>& logs, const std::string& path, int last_line) {
  for (const DriveLog& log : logs)
    if (static_cast<int>(log.rows.size()) < kMinLogRows)
      throw InputError(path, log.rows.empty() ? last_line : log.rows.back().line,
                       "log too short: " + std::to_string(log.rows.size()) + " data rows" +
                           (logs.size() > 1 ? " in recording " + log.name : std::string()) + ", needs at least " +
                           std::to_string(kMinLogRows));
}

}  // namespace

std::vector<DriveLog> readDriveLogCsv(const std::string& path, const TorqueConversion& conversion,
                                      const ColumnMap& columns) {
  const track::TextFile file = track::readTextFile(path);
  std::size_t header_index = 0;
  while (header_index < file.lines.size() && track::isBlank(file.lines[header_index])) ++header_index;
  const int header_line = static_cast<int>(header_index) + 1;
  std::string header = track::trim(file.lines[header_index]);
  if (!header.empty() && header[0] == '#') header = track::trim(header.substr(1));
  const HeaderColumns cols(track::splitCells(header), columns);
  const std::string map_note = columns.file.empty() ? "" : " (column map " + columns.file + ")";
  const LogLayout layout = requireColumns(cols, path, header_line, map_note);

  std::vector<DriveLog> logs(1);
  logs[0].name = path;
  logs[0].channels = layout.channels;
  int last_line = header_line;
  for (std::size_t k = header_index + 1; k < file.lines.size(); ++k) {
    if (track::isBlank(file.lines[k])) continue;
    const int line = static_cast<int>(k) + 1;
    last_line = line;
    const LogSample s = rowSample(cols, layout, conversion, track::splitCells(file.lines[k]), path, line);
    addSample(logs, s, cols, layout, columns.split_time_restarts, path);
  }
  checkLogLengths(logs, path, last_line);
  return logs;
}

void checkExcitation(const std::vector<DriveLog>& logs) {
  if (logs.empty()) throw InputError("", 0, "no log to identify from");
  const DriveLog& last = logs.back();
  const int last_line = last.rows.empty() ? 0 : last.rows.back().line;
  double steer = 0.0, speed_range = 0.0;
  int dynamic_rows = 0;
  for (const DriveLog& l : logs) {
    double v_lo = INFINITY, v_hi = -INFINITY;
    for (const LogSample& s : l.rows) {
      if (s.vx_mps > kFitSpeedMin_mps) {
        steer = std::max(steer, std::abs(s.delta_rad));
        ++dynamic_rows;
      }
      v_lo = std::min(v_lo, s.vx_mps);
      v_hi = std::max(v_hi, s.vx_mps);
    }
    speed_range = std::max(speed_range, v_hi - v_lo);
  }
  if (dynamic_rows < kMinLogRows)
    throw InputError(last.name, last_line, "no excitation: fewer than " + std::to_string(kMinLogRows) +
                                               " rows above 3.5 m/s (the dynamic model's range)");
  if (steer < kSteeringExcitation_rad)
    throw InputError(last.name, last_line, "no excitation: the car never steers (|delta_rad| stays below 0.02 rad "
                                           "above 3.5 m/s), the tyres cannot be identified");
  if (speed_range < kSpeedExcitation_mps)
    throw InputError(last.name, last_line, "no excitation: the speed never varies by 3 m/s within a log, drag and "
                                           "rolling resistance cannot be told apart");
}

}  // namespace codrive::identify
