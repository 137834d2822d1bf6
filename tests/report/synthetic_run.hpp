#pragma once
// A closed-loop run's outputs without driving the simulator: a car lapping a circle at constant
// speed, written with the real writers (summary.json, log.csv, mpc_steps.csv) and the report's
// track and line files, so the report's tests and benchmark read what a run writes, at any
// number of laps. The plant is the bundled vehicle's (config/vehicle.yaml).
#include <cmath>
#include <fstream>
#include <string>

#include "report/output_file.hpp"
#include "report/summary_writer.hpp"
#include "sim/car/car_params.hpp"
#include "loop/run_summary.hpp"

namespace codrive::testing {

struct SyntheticRun {
  std::string stack = "full";
  int laps = 2;
  double radius_m = 60.0;   ///< 377 m a lap, as long as the default circuit
  double speed_mps = 15.0;  ///< 25 s a lap
  double lap_time_offset_s = 0.0;
};

inline void writeSyntheticRun(const std::string& dir, const SyntheticRun& o) {
  report::ensureDirectory(dir);
  const double length_m = 2.0 * M_PI * o.radius_m;
  const double lap_s = length_m / o.speed_mps;
  sim::RunSummary s;
  s.stack = o.stack;
  s.track = "synthetic_circle";
  s.plant = sim::PlantKind::kCar;
  s.plant_params = sim::loadCarParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  s.tro_lap_time_s = lap_s - 1.0;
  s.completed = true;
  const double dt_s = 0.005;  // the LLC's 200 Hz
  const long rows = std::lround(o.laps * lap_s / dt_s);
  s.log.reserve(rows);
  for (long k = 1; k < rows; ++k) {
    const double t = k * dt_s;
    const double arc = o.speed_mps * t;
    const double phi = arc / o.radius_m;
    sim::LogRow r{};
    r.t_s = t;
    r.lap = 1 + static_cast<int>(arc / length_m);
    r.x_m = o.radius_m * std::sin(phi);
    r.y_m = o.radius_m * (1.0 - std::cos(phi));
    r.psi_rad = std::remainder(phi, 2.0 * M_PI);
    r.vx_mps = o.speed_mps + 0.5 * std::sin(7.0 * phi);
    r.ay_mps2 = o.speed_mps * o.speed_mps / o.radius_m;
    r.ax_mps2 = 2.0 * std::cos(7.0 * phi);
    r.s_m = std::fmod(arc, length_m);
    r.delta_rad = 1.53 / o.radius_m;
    r.torque_fl_nm = r.torque_fr_nm = r.torque_rl_nm = r.torque_rr_nm = 40.0 + 20.0 * std::sin(3.0 * phi);
    r.yaw_moment_nm = 100.0 * std::sin(11.0 * phi);
    // what the car's computer had; the truth lies 5 cm outside and is 10 % faster
    r.t_est_s = t - 0.005;
    r.n_m = 0.0;
    r.truth.x_m = (o.radius_m + 0.05) * std::sin(phi);
    r.truth.y_m = o.radius_m - (o.radius_m + 0.05) * std::cos(phi);
    r.truth.psi_rad = r.psi_rad;
    r.truth.vx_mps = 1.1 * r.vx_mps;
    r.truth.ax_mps2 = r.ax_mps2;
    r.truth.ay_mps2 = r.ay_mps2;
    r.truth.delta_rad = r.delta_rad;
    r.truth.s_m = r.s_m;
    r.truth.n_m = -0.05;
    r.truth.torque_nm.fill(r.torque_fl_nm);
    s.log.push_back(r);
  }
  for (int l = 1; l <= o.laps; ++l) s.laps.push_back({l, lap_s + o.lap_time_offset_s + 0.1 * l, false, 0.0});
  for (long k = 0; k * 0.025 < o.laps * lap_s; ++k) s.mpc_steps.push_back({k * 0.025, 1e-3 * (2.0 + (k % 7)), k % 97 != 0});
  std::vector<double> solve_s;
  for (const sim::MpcStepRecord& m : s.mpc_steps) solve_s.push_back(m.solve_s);
  s.mpc = sim::TimingStats::of(solve_s);
  s.finalise();
  report::writeSummaryJson(s, dir + "/summary.json");
  report::writeLogCsv(s, dir + "/log.csv");
  report::writeMpcStepsCsv(s, dir + "/mpc_steps.csv");

  // the line and the track the report draws the run against: the circle, 4 m wide
  std::ofstream line = report::openOutput(dir + "/raceline.csv");
  line << "s_m,x_m,y_m,psi_rad,kappa_radpm,n_m,mu_rad,vx_mps,vy_mps,r_radps,fm_n,delta_rad,dfm_nps,ddelta_radps,mtv_nm,t_s\n";
  std::ofstream track = report::openOutput(dir + "/track.csv");
  track << "s_m,x_m,y_m,left_x_m,left_y_m,right_x_m,right_y_m\n";
  for (int i = 0; i <= 400; ++i) {
    const double sm = length_m * i / 400, phi = sm / o.radius_m;
    const double x = o.radius_m * std::sin(phi), y = o.radius_m * (1.0 - std::cos(phi));
    line << sm << ',' << x << ',' << y << ',' << phi << ',' << 1.0 / o.radius_m << ",0,0," << o.speed_mps + 1.0
         << ",0," << (o.speed_mps + 1.0) / o.radius_m << ",200,0.025,0,0,50," << sm / (o.speed_mps + 1.0) << '\n';
    auto at = [&](double r) { return std::to_string(r * std::sin(phi)) + ',' + std::to_string(o.radius_m - r * std::cos(phi)); };
    track << sm << ',' << x << ',' << y << ',' << at(o.radius_m - 2.0) << ',' << at(o.radius_m + 2.0) << '\n';
  }
}

}  // namespace codrive::testing
