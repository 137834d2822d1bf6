#pragma once
// Reading drive logs for identification, and the checks that a set of logs can identify the
// planning model at all. Columns (header line, comma separated, any order, others ignored):
//   t_s, vx_mps, vy_mps, r_radps, ax_mps2, ay_mps2, delta_rad, and either
//   torque_fl_nm, torque_fr_nm, torque_rl_nm, torque_rr_nm (converted by TorqueConversion)
//   or fm_n (motor force per axle) with an optional mtv_nm (yaw moment, 0 when absent).
// codrive simulate's and codrive maneuver's DIR/log.csv qualify. Every error is an
// InputError naming the file and the line.
#include <string>
#include <vector>

#include "identify/log_sample.hpp"

namespace codrive::identify {

/// Fewest data rows a log must hold.
inline constexpr int kMinLogRows = 100;

DriveLog readDriveLogCsv(const std::string& path, const TorqueConversion& conversion);

/// The logs together must steer (|delta| above 0.02 rad somewhere), vary their speed (by 3 m/s
/// or more within one log) and drive above the dynamic-model speed; InputError otherwise,
/// located at the last line of the last log.
void checkExcitation(const std::vector<DriveLog>& logs);

}  // namespace codrive::identify
