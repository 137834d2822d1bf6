#include "report/line_data.hpp"

#include <cmath>
#include <filesystem>
#include <map>

#include "core/angles.hpp"
#include "report/csv_table.hpp"
#include "report/downsample.hpp"

namespace codrive::report {

using core::kRadToDeg;

namespace {
constexpr double kTroLineStep_m = 1.0;

nlohmann::json xy(const CsvTable& t, const std::string& x, const std::string& y, const std::vector<std::size_t>& rows) {
  return {{"x", pick(t.column(x), rows, 2)}, {"y", pick(t.column(y), rows, 2)}};
}
}  // namespace

nlohmann::json troData(const std::string& raceline_csv, const std::string& label, double lap_time_s,
                       double wheel_radius_m) {
  const CsvTable t =
      readCsvTable(raceline_csv, {"s_m", "x_m", "y_m", "vx_mps", "delta_rad", "mtv_nm", "fm_n", "t_s"});
  const std::vector<std::size_t> rows = everyDistance(t.column("s_m"), 0, t.rows(), kTroLineStep_m);
  nlohmann::json j{{"label", label},
                   {"lap_time_s", lap_time_s},
                   {"s_m", pick(t.column("s_m"), rows, 2)},
                   {"x_m", pick(t.column("x_m"), rows, 2)},
                   {"y_m", pick(t.column("y_m"), rows, 2)},
                   {"vx_mps", pick(t.column("vx_mps"), rows, 2)},
                   {"delta_deg", pick(t.column("delta_rad"), rows, 2, kRadToDeg)},
                   {"mtv_nm", pick(t.column("mtv_nm"), rows, 1)}};
  // F_M is the motor force per axle: the four wheels together deliver 2 F_M r
  if (wheel_radius_m > 0.0) j["torque_nm"] = pick(t.column("fm_n"), rows, 1, 2.0 * wheel_radius_m);
  return j;
}

nlohmann::json trackData(const std::string& dir) {
  if (!std::filesystem::exists(dir + "/track.csv")) return nullptr;
  const CsvTable t =
      readCsvTable(dir + "/track.csv", {"s_m", "x_m", "y_m", "left_x_m", "left_y_m", "right_x_m", "right_y_m"});
  std::vector<std::size_t> rows(t.rows());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  nlohmann::json j{{"length_m", t.rows() ? t.column("s_m").back() : 0.0},
                   {"centre", xy(t, "x_m", "y_m", rows)},
                   {"left", xy(t, "left_x_m", "left_y_m", rows)},
                   {"right", xy(t, "right_x_m", "right_y_m", rows)},
                   {"cones", nlohmann::json::object()}};
  if (std::filesystem::exists(dir + "/cones.csv")) {
    const CsvTable c = readCsvTable(dir + "/cones.csv", {"tag", "x_m", "y_m"}, {"tag"});
    std::map<std::string, std::vector<std::size_t>> by_tag;
    for (std::size_t i = 0; i < c.rows(); ++i) by_tag[c.text("tag")[i]].push_back(i);
    for (const auto& [tag, idx] : by_tag) j["cones"][tag] = xy(c, "x_m", "y_m", idx);
  }
  return j;
}

}  // namespace codrive::report
