#pragma once
// The page's data of the offline side: the TRO line (raceline.csv) and the track's geometry
// (track.csv, cones.csv), thinned to about a metre.
#include <string>

#include <nlohmann/json.hpp>

namespace codrive::report {

/// raceline.csv as {label, lap_time_s, s_m, x_m, y_m, vx_mps, delta_deg, mtv_nm, torque_nm}
/// (torque_nm, the four wheels' sum 2 F_M r, only for wheel_radius_m > 0).
nlohmann::json troData(const std::string& raceline_csv, const std::string& label, double lap_time_s,
                       double wheel_radius_m);
/// track.csv (and cones.csv) in dir as {length_m, centre, left, right: {x, y}, cones: {tag: {x, y}}};
/// null when dir has no track.csv.
nlohmann::json trackData(const std::string& dir);

}  // namespace codrive::report
