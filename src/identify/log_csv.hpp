#pragma once
// Reading drive logs for identification, and the checks that a set of logs can identify the
// planning model at all. Columns (header line, comma separated, any order, others ignored; a
// column map renames them and converts their units, column_map.hpp):
//   t_s (the computer's clock), t_est_s (the estimate's stamp; optional, else t_s), vx_mps,
//   r_radps, delta_rad (measured), vy_mps and ay_mps2 (at least one), ax_mps2 (optional:
//   without it drag and rolling resistance are not identified), and either torque_fl_nm,
//   torque_fr_nm, torque_rl_nm, torque_rr_nm (the commanded wheel torques, converted by
//   TorqueConversion) or fm_n (motor force per axle) with an optional mtv_nm (yaw moment).
// Wheel speeds and the steering rate are not needed. Columns named true_* (a simulator's
// truth) are never read. codrive simulate's, maneuver's and identify's own log.csv qualify.
// Time must increase from row to row; a recording restart (time going back) is an error unless
// the column map says time_restarts: split, which makes each recording a log of its own. Rows
// that repeat the previous estimate's stamp hold no new measurement and are dropped. Every
// value is checked against its physical range, so degrees read as radians are caught. Every
// error is an InputError naming the file, the line and the column.
#include <string>
#include <vector>

#include "identify/column_map.hpp"
#include "identify/log_sample.hpp"

namespace codrive::identify {

/// Fewest data rows a log must hold.
inline constexpr int kMinLogRows = 100;

/// The log's recordings (one, or one per restart with time_restarts: split).
std::vector<DriveLog> readDriveLogCsv(const std::string& path, const TorqueConversion& conversion,
                                      const ColumnMap& columns = {});

/// The logs together must steer (|delta| above 0.02 rad somewhere), vary their speed (by 3 m/s
/// or more within one log) and drive above the dynamic-model speed; InputError otherwise,
/// located at the last line of the last log.
void checkExcitation(const std::vector<DriveLog>& logs);

}  // namespace codrive::identify
