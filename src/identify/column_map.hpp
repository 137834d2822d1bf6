#pragma once
// How a team's own log maps onto the signals identification reads (identify --columns MAP.yaml),
// so logs from another tool need no rewriting:
//   columns:
//     t_s: time                                # the team's column name, in codrive's unit
//     t_est_s: {column: est_stamp, unit: ms}
//     r_radps: {column: yaw_rate, unit: deg/s, sign: -1}   # their yaw rate is clockwise-positive
//     delta_rad: {column: steer, unit: deg}
//   time_restarts: split                       # or error (default)
// Each key is one of codrive's signals (kSignals); `unit` one of that signal's units (s, ms, us,
// ns; m/s, km/h; rad/s, deg/s; m/s^2, g; rad, deg; N m; N, kN), `sign` +1 or -1. Signals left out
// keep codrive's own column name. A signal mapped to a plant-truth column (true_*) is refused:
// identification reads only what the car measured. Without a map, the identity.
#include <map>
#include <string>
#include <vector>

namespace codrive::identify {

struct ColumnSource {
  std::string column;   ///< the column's name in the log's header
  double scale = 1.0;   ///< codrive value = scale * logged value (unit and sign)
};

struct ColumnMap {
  std::string file;                          ///< the map file ("" without a map)
  std::map<std::string, ColumnSource> signals;  ///< codrive signal -> the team's column
  bool split_time_restarts = false;          ///< time_restarts: split
  /// The column a signal is read from (its own name without a mapping).
  ColumnSource source(const std::string& signal) const;
};

/// codrive's signals a log may carry, in codrive's units.
extern const std::vector<std::string> kSignals;

/// Reads a column map; every error is an InputError naming the map file and line.
ColumnMap readColumnMap(const std::string& path);

}  // namespace codrive::identify
