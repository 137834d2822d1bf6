#include "report/log_writer.hpp"

#include <stdexcept>

#include "report/output_file.hpp"

namespace codrive::report {

namespace {

using Row = sim::LogRow;

std::vector<LogColumn> makeColumns() {
  return {
      // what the car's computer has
      {"t_s", [](const Row& r) { return r.t_s; }},
      {"t_est_s", [](const Row& r) { return r.t_est_s; }},
      {"lap", [](const Row& r) { return static_cast<double>(r.lap); }},
      {"x_m", [](const Row& r) { return r.x_m; }},
      {"y_m", [](const Row& r) { return r.y_m; }},
      {"psi_rad", [](const Row& r) { return r.psi_rad; }},
      {"vx_mps", [](const Row& r) { return r.vx_mps; }},
      {"vy_mps", [](const Row& r) { return r.vy_mps; }},
      {"r_radps", [](const Row& r) { return r.r_radps; }},
      {"ax_mps2", [](const Row& r) { return r.ax_mps2; }},
      {"ay_mps2", [](const Row& r) { return r.ay_mps2; }},
      {"s_m", [](const Row& r) { return r.s_m; }},
      {"n_m", [](const Row& r) { return r.n_m; }},
      {"mu_rad", [](const Row& r) { return r.mu_rad; }},
      {"target_ax_mps2", [](const Row& r) { return r.target_ax_mps2; }},
      {"target_r_radps", [](const Row& r) { return r.target_r_radps; }},
      {"target_delta_rad", [](const Row& r) { return r.target_delta_rad; }},
      {"delta_rad", [](const Row& r) { return r.delta_rad; }},
      {"delta_cmd_rad", [](const Row& r) { return r.delta_cmd_rad; }},
      {"torque_fl_nm", [](const Row& r) { return r.torque_fl_nm; }},
      {"torque_fr_nm", [](const Row& r) { return r.torque_fr_nm; }},
      {"torque_rl_nm", [](const Row& r) { return r.torque_rl_nm; }},
      {"torque_rr_nm", [](const Row& r) { return r.torque_rr_nm; }},
      {"yaw_moment_nm", [](const Row& r) { return r.yaw_moment_nm; }},
      {"mtv_plan_nm", [](const Row& r) { return r.mtv_plan_nm; }},
      {"fm_plan_n", [](const Row& r) { return r.fm_plan_n; }},
      {"slip_fl_1", [](const Row& r) { return r.slip_fl_1; }},
      {"slip_fr_1", [](const Row& r) { return r.slip_fr_1; }},
      {"slip_rl_1", [](const Row& r) { return r.slip_rl_1; }},
      {"slip_rr_1", [](const Row& r) { return r.slip_rr_1; }},
      {"emergency", [](const Row& r) { return r.emergency ? 1.0 : 0.0; }},
      {"delay_shift_s", [](const Row& r) { return r.delay_shift_s; }},
      {"grip_factor_1", [](const Row& r) { return r.grip_factor_1; }},
      {"lateral_grip_factor_1", [](const Row& r) { return r.lateral_grip_factor_1; }},
      // the plant's truth
      {"true_x_m", [](const Row& r) { return r.truth.x_m; }},
      {"true_y_m", [](const Row& r) { return r.truth.y_m; }},
      {"true_psi_rad", [](const Row& r) { return r.truth.psi_rad; }},
      {"true_vx_mps", [](const Row& r) { return r.truth.vx_mps; }},
      {"true_vy_mps", [](const Row& r) { return r.truth.vy_mps; }},
      {"true_r_radps", [](const Row& r) { return r.truth.r_radps; }},
      {"true_ax_mps2", [](const Row& r) { return r.truth.ax_mps2; }},
      {"true_ay_mps2", [](const Row& r) { return r.truth.ay_mps2; }},
      {"true_delta_rad", [](const Row& r) { return r.truth.delta_rad; }},
      {"true_s_m", [](const Row& r) { return r.truth.s_m; }},
      {"true_n_m", [](const Row& r) { return r.truth.n_m; }},
      {"true_mu_rad", [](const Row& r) { return r.truth.mu_rad; }},
      {"true_excess_m", [](const Row& r) { return r.truth.excess_m; }},
      {"true_torque_fl_nm", [](const Row& r) { return r.truth.torque_nm[kFL]; }},
      {"true_torque_fr_nm", [](const Row& r) { return r.truth.torque_nm[kFR]; }},
      {"true_torque_rl_nm", [](const Row& r) { return r.truth.torque_nm[kRL]; }},
      {"true_torque_rr_nm", [](const Row& r) { return r.truth.torque_nm[kRR]; }},
      {"true_slip_fl_1", [](const Row& r) { return r.truth.slip_ratio_1[kFL]; }},
      {"true_slip_fr_1", [](const Row& r) { return r.truth.slip_ratio_1[kFR]; }},
      {"true_slip_rl_1", [](const Row& r) { return r.truth.slip_ratio_1[kRL]; }},
      {"true_slip_rr_1", [](const Row& r) { return r.truth.slip_ratio_1[kRR]; }},
  };
}

void write(const std::vector<sim::LogRow>& rows, const std::string& path, const std::vector<const LogColumn*>& columns) {
  std::ofstream out = openOutput(path);
  out.precision(9);
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c]->name;
  out << '\n';
  for (const sim::LogRow& r : rows) {
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c]->value(r);
    out << '\n';
  }
}

}  // namespace

const std::vector<LogColumn>& logColumns() {
  static const std::vector<LogColumn> columns = makeColumns();
  return columns;
}

void writeLogCsv(const std::vector<sim::LogRow>& rows, const std::string& path) {
  std::vector<const LogColumn*> all;
  for (const LogColumn& c : logColumns()) all.push_back(&c);
  write(rows, path, all);
}

void writeLogCsv(const sim::RunSummary& run, const std::string& path) { writeLogCsv(run.log, path); }

void writeLogCsv(const std::vector<sim::LogRow>& rows, const std::string& path,
                 const std::vector<std::string>& names) {
  std::vector<const LogColumn*> chosen;
  for (const std::string& name : names) {
    const LogColumn* found = nullptr;
    for (const LogColumn& c : logColumns())
      if (name == c.name) found = &c;
    if (!found) throw std::invalid_argument("log.csv has no column '" + name + "'");
    chosen.push_back(found);
  }
  write(rows, path, chosen);
}

}  // namespace codrive::report
