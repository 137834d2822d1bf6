#include "report/raceline_writer.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "report/output_file.hpp"

namespace codrive::report {

namespace {

using Line = planning::Raceline;
namespace X = model::X;
namespace U = model::U;

std::vector<RacelineColumn> makeRacelineColumns() {
  return {
      {"s_m", [](const Line& l, int k) { return l.s_m[k]; }},
      {"x_m", [](const Line& l, int k) { return l.x_m[k]; }},
      {"y_m", [](const Line& l, int k) { return l.y_m[k]; }},
      {"psi_rad", [](const Line& l, int k) { return l.psi_rad[k]; }},
      {"kappa_radpm", [](const Line& l, int k) { return l.kappa_radpm[k]; }},
      {"n_m", [](const Line& l, int k) { return l.x[k](X::kN); }},
      {"mu_rad", [](const Line& l, int k) { return l.x[k](X::kMu); }},
      {"vx_mps", [](const Line& l, int k) { return l.x[k](X::kVx); }},
      {"vy_mps", [](const Line& l, int k) { return l.x[k](X::kVy); }},
      {"r_radps", [](const Line& l, int k) { return l.x[k](X::kR); }},
      {"fm_n", [](const Line& l, int k) { return l.x[k](X::kFm); }},
      {"delta_rad", [](const Line& l, int k) { return l.x[k](X::kDelta); }},
      {"dfm_nps", [](const Line& l, int k) { return l.u[k](U::kDFm); }},
      {"ddelta_radps", [](const Line& l, int k) { return l.u[k](U::kDDelta); }},
      {"mtv_nm", [](const Line& l, int k) { return l.u[k](U::kMtv); }},
      {"t_s", [](const Line& l, int k) { return l.t_s[k]; }},
  };
}

}  // namespace

const std::vector<RacelineColumn>& racelineColumns() {
  static const std::vector<RacelineColumn> columns = makeRacelineColumns();
  return columns;
}

void writeRacelineCsv(const planning::Raceline& line, const std::string& path) {
  const std::vector<RacelineColumn>& columns = racelineColumns();
  std::ofstream out = openOutput(path);
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c].name;
  out << '\n';
  for (int k = 0; k < line.size(); ++k) {
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c].value(line, k);
    out << '\n';
  }
}

void writeRacelineTum(const planning::Raceline& line, const std::string& path) {
  std::ofstream out = openOutput(path);
  out << "# s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2\n";
  for (int k = 0; k < line.size(); ++k) {
    // heading of the driven line with 0 = north (+y), counter-clockwise positive
    const double psi_north = std::remainder(line.course_rad[k] - M_PI / 2.0, 2.0 * M_PI);
    out << line.arc_m[k] << "; " << line.x_m[k] << "; " << line.y_m[k] << "; " << psi_north << "; "
        << line.kappa_radpm[k] << "; " << line.speed_mps[k] << "; " << line.ax_mps2[k] << '\n';
  }
}

nlohmann::json troJson(const planning::TroResult& tro, const planning::Raceline& line, const nlohmann::json& settings,
                       const planning::TroAccuracy* accuracy, const nlohmann::json& sections) {
  nlohmann::json j;
  j["status"] = tro.status;
  j["solver"] = tro.solver;
  j["lap_time_s"] = tro.lap_time_s;
  j["stages"] = tro.path.size();
  j["ds_m"] = tro.path.ds_m;
  j["solve_time_s"] = tro.solve_time_s;
  j["iterations"] = tro.iterations;
  j["track_length_m"] = tro.path.length_m;
  j["raceline_length_m"] = line.length_m;
  j["max_constraint_violation"] = tro.max_constraint_violation;
  j["point_mass_centre_line_lap_time_s"] = tro.centre_line_lap_time_s;
  double vmax = 0.0;
  for (double v : line.speed_mps) vmax = std::max(vmax, v);
  j["max_speed_mps"] = vmax;
  j["settings"] = settings;
  if (accuracy) {
    nlohmann::json defect, where;
    for (int i = 0; i < model::kNx; ++i) {
      defect[model::stateName(i)] = accuracy->max_defect[i];
      where[model::stateName(i)] = accuracy->max_defect_s_m[i];
    }
    j["accuracy"] = {{"fine_step_s", accuracy->fine_step_s},
                     {"lap_time_fine_s", accuracy->lap_time_fine_s},
                     {"lap_time_euler_s", accuracy->lap_time_euler_s},
                     {"max_stage_defect", defect},
                     {"max_stage_defect_s_m", where},
                     {"euler_unstable_stages", accuracy->euler_unstable_stages},
                     {"fastest_unstable_vx_mps", accuracy->fastest_unstable_vx_mps},
                     {"slowest_vx_mps", accuracy->slowest_vx_mps}};
  }
  for (const auto& [key, value] : sections.items()) j[key] = value;
  return j;
}

void writeTroJson(const planning::TroResult& tro, const planning::Raceline& line, const std::string& path,
                  const nlohmann::json& settings, const planning::TroAccuracy* accuracy,
                  const nlohmann::json& sections) {
  openOutput(path) << troJson(tro, line, settings, accuracy, sections).dump(2) << '\n';
}

}  // namespace codrive::report
