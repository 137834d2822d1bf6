#include "report/summary_writer.hpp"

#include "report/output_file.hpp"

namespace codrive::report {

nlohmann::json summaryJson(const sim::RunSummary& s) {
  nlohmann::json j;
  j["stack"] = s.stack;
  j["track"] = s.track;
  j["plant"] = s.plant;
  j["laps"] = nlohmann::json::array();
  for (const sim::LapRecord& l : s.laps)
    j["laps"].push_back({{"lap", l.lap}, {"time_s", l.time_s}, {"left_track", l.left_track},
                         {"max_abs_n_excess_m", l.max_abs_n_excess_m}});
  j["best_lap_s"] = s.best_lap_s;
  j["mean_lap_s"] = s.mean_lap_s;
  j["left_track"] = s.left_track;
  j["completed"] = s.completed;
  j["failure"] = s.failure;
  j["tro_lap_time_s"] = s.tro_lap_time_s;
  j["mpc"] = {{"solves", s.mpc.count}, {"median_ms", s.mpc.median_ms}, {"p99_ms", s.mpc.p99_ms},
              {"max_ms", s.mpc.max_ms}, {"mean_ms", s.mpc.mean_ms}, {"failures", s.mpc_failures}};
  j["llc"] = {{"ticks", s.llc.count}, {"median_ms", s.llc.median_ms}, {"max_ms", s.llc.max_ms}};
  j["emergency"] = {{"activations", s.emergency_activations}, {"time_s", s.emergency_time_s}};
  j["yaw_rate_rms_error_radps"] = s.yaw_rate_rms_error_radps;
  j["yaw_rate_rms_relative_1"] = s.yaw_rate_rms_relative_1;
  j["max_slip_ratio_1"] = s.max_slip_ratio_1;
  j["slip_band_fraction_1"] = s.slip_band_fraction_1;
  j["max_abs_n_excess_m"] = s.max_abs_n_excess_m;
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = s.wall_time_s;
  j["realtime_factor"] = s.realtime_factor;
  j["max_ay_mps2"] = s.max_ay_mps2;
  j["max_ax_mps2"] = s.max_ax_mps2;
  j["min_ax_mps2"] = s.min_ax_mps2;
  return j;
}

void writeSummaryJson(const sim::RunSummary& run, const std::string& path) {
  openOutput(path) << summaryJson(run).dump(2) << '\n';
}

void writeLogCsv(const sim::RunSummary& run, const std::string& path) {
  std::ofstream out = openOutput(path);
  out.precision(9);
  out << "t_s,lap,x_m,y_m,psi_rad,vx_mps,vy_mps,r_radps,ax_mps2,ay_mps2,s_m,n_m,mu_rad,excess_m,target_ax_mps2,"
         "target_r_radps,target_delta_rad,delta_rad,delta_cmd_rad,torque_fl_nm,torque_fr_nm,torque_rl_nm,torque_rr_nm,"
         "yaw_moment_nm,mtv_plan_nm,fm_plan_n,slip_fl_1,slip_fr_1,slip_rl_1,slip_rr_1,emergency\n";
  for (const sim::LogRow& r : run.log) {
    out << r.t_s << ',' << r.lap << ',' << r.x_m << ',' << r.y_m << ',' << r.psi_rad << ',' << r.vx_mps << ','
        << r.vy_mps << ',' << r.r_radps << ',' << r.ax_mps2 << ',' << r.ay_mps2 << ',' << r.s_m << ',' << r.n_m << ','
        << r.mu_rad << ',' << r.excess_m << ',' << r.target_ax_mps2 << ',' << r.target_r_radps << ','
        << r.target_delta_rad << ',' << r.delta_rad << ',' << r.delta_cmd_rad << ',' << r.torque_fl_nm << ','
        << r.torque_fr_nm << ',' << r.torque_rl_nm << ',' << r.torque_rr_nm << ',' << r.yaw_moment_nm << ','
        << r.mtv_plan_nm << ',' << r.fm_plan_n << ',' << r.slip_fl_1 << ',' << r.slip_fr_1 << ',' << r.slip_rl_1 << ','
        << r.slip_rr_1 << ',' << (r.emergency ? 1 : 0) << '\n';
  }
}

}  // namespace codrive::report
