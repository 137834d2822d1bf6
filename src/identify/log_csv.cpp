#include "identify/log_csv.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "track/text_input.hpp"

namespace codrive::identify {
namespace {

constexpr double kMaxAbs = 1e9;  // no signal of a car's log is this large
constexpr double kSteeringExcitation_rad = 0.02;
constexpr double kSpeedExcitation_mps = 3.0;
constexpr double kDynamicSpeed_mps = 3.5;

}  // namespace

DriveLog readDriveLogCsv(const std::string& path, const TorqueConversion& conversion) {
  const track::TextFile file = track::readTextFile(path);
  std::size_t header_index = 0;
  while (header_index < file.lines.size() && track::isBlank(file.lines[header_index])) ++header_index;
  const int header_line = static_cast<int>(header_index) + 1;
  std::string header = track::trim(file.lines[header_index]);
  if (!header.empty() && header[0] == '#') header = track::trim(header.substr(1));
  std::map<std::string, int> column;
  const std::vector<std::string> names = track::splitCells(header);
  for (std::size_t i = 0; i < names.size(); ++i) column.emplace(track::trim(names[i]), static_cast<int>(i));

  const char* required[] = {"t_s", "vx_mps", "vy_mps", "r_radps", "ax_mps2", "ay_mps2", "delta_rad"};
  for (const char* c : required)
    if (!column.count(c))
      throw InputError(path, header_line, std::string("missing column '") + c +
                                              "' (a log needs t_s, vx_mps, vy_mps, r_radps, ax_mps2, ay_mps2, "
                                              "delta_rad and the torque_*_nm columns or fm_n)");
  const char* torque_names[] = {"torque_fl_nm", "torque_fr_nm", "torque_rl_nm", "torque_rr_nm"};
  const bool has_torques = std::all_of(std::begin(torque_names), std::end(torque_names),
                                       [&](const char* c) { return column.count(c) > 0; });
  if (!has_torques && !column.count("fm_n")) {
    std::string missing;
    for (const char* c : torque_names)
      if (!column.count(c)) missing = c;
    throw InputError(path, header_line, "missing column '" + missing +
                                            "': needs torque_fl_nm, torque_fr_nm, torque_rl_nm, torque_rr_nm or fm_n");
  }
  const bool has_mtv = column.count("mtv_nm") > 0;

  DriveLog log;
  log.name = path;
  int last_line = header_line;
  for (std::size_t k = header_index + 1; k < file.lines.size(); ++k) {
    if (track::isBlank(file.lines[k])) continue;
    const int line = static_cast<int>(k) + 1;
    last_line = line;
    const std::vector<std::string> cells = track::splitCells(file.lines[k]);
    auto number = [&](const std::string& name) {
      const int i = column.at(name);
      if (i >= static_cast<int>(cells.size()))
        throw InputError(path, line, "row has " + std::to_string(cells.size()) + " cells, column '" + name +
                                         "' is number " + std::to_string(i + 1));
      return track::parseNumber(cells[i], path, line, name, kMaxAbs);
    };
    LogSample s;
    s.line = line;
    s.t_s = number("t_s");
    s.vx_mps = number("vx_mps");
    s.vy_mps = number("vy_mps");
    s.r_radps = number("r_radps");
    s.ax_mps2 = number("ax_mps2");
    s.ay_mps2 = number("ay_mps2");
    s.delta_rad = number("delta_rad");
    if (has_torques) {
      const WheelArray t{number("torque_fl_nm"), number("torque_fr_nm"), number("torque_rl_nm"),
                         number("torque_rr_nm")};
      s.fm_n = conversion.motorForce_n(t);
      s.mtv_nm = conversion.yawMoment_nm(t);
    } else {
      s.fm_n = number("fm_n");
      s.mtv_nm = has_mtv ? number("mtv_nm") : 0.0;
    }
    if (!log.rows.empty() && !(s.t_s > log.rows.back().t_s))
      throw InputError(path, line, "t_s must increase from row to row");
    log.rows.push_back(s);
  }
  if (static_cast<int>(log.rows.size()) < kMinLogRows)
    throw InputError(path, last_line, "log too short: " + std::to_string(log.rows.size()) + " data rows, needs at least " +
                                          std::to_string(kMinLogRows));
  return log;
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
      if (s.vx_mps > kDynamicSpeed_mps) {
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
