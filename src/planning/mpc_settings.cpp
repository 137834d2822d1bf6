#include "planning/mpc_settings.hpp"

#include "core/error.hpp"
#include "core/yaml_strict.hpp"
#include "planning/emergency_settings.hpp"
#include "planning/grip_observer.hpp"
#include "solver/qp/qp_settings.hpp"

namespace codrive::planning {

const core::SettingsTable<MpcSettings>& mpcSettingsTable() {
  using S = MpcSettings;
  static const core::SettingsTable<S> table = {
      {"horizon.stages_1", "1", 2, 400, [](S& s) -> auto& { return s.horizon; }},
      {"horizon.rate_hz", "Hz", 1.0, 1000.0, [](S& s) -> auto& { return s.rate_hz; }},
      {"horizon.time_scaling_1", "1", 0.1, 10.0, [](S& s) -> auto& { return s.time_scaling; }},
      {"horizon.rk2_substeps_1", "1", 1, 20, [](S& s) -> auto& { return s.rk2_substeps; }},
      {"horizon.rk2_substeps_below_mps", "m/s", 0.0, 1e3, [](S& s) -> auto& { return s.rk2_substeps_below_mps; }},
      {"horizon.terminal_n_band_m", "m", 0.0, 100.0, [](S& s) -> auto& { return s.terminal_n_band_m; }},
      {"cost.r_dfm_s2pn2", "s^2/N^2", 0.0, 1e3, [](S& s) -> auto& { return s.weights.r_dfm; }},
      {"cost.r_ddelta_s2prad2", "s^2/rad^2", 0.0, 1e3, [](S& s) -> auto& { return s.weights.r_ddelta; }},
      {"cost.r_mtv_pn2m2", "1/(N m)^2", 0.0, 1e3, [](S& s) -> auto& { return s.weights.r_mtv; }},
      {"cost.q_beta_prad2", "1/rad^2", 0.0, 1e6, [](S& s) -> auto& { return s.weights.q_beta; }},
      {"cost.q_n_pm2", "1/m^2", 0.0, 1e6, [](S& s) -> auto& { return s.weights.q_n; }},
      {"soft_constraints.track_lin_pm", "1/m", 0.0, 1e9, [](S& s) -> auto& { return s.soft_track_lin; }},
      {"soft_constraints.track_quad_pm2", "1/m^2", 0.0, 1e9, [](S& s) -> auto& { return s.soft_track_quad; }},
      {"soft_constraints.ellipse_lin_1", "1", 0.0, 1e9, [](S& s) -> auto& { return s.soft_ellipse_lin; }},
      {"soft_constraints.ellipse_quad_1", "1", 0.0, 1e9, [](S& s) -> auto& { return s.soft_ellipse_quad; }},
      {"soft_constraints.terminal_speed_lin_spm", "s/m", 0.0, 1e9, [](S& s) -> auto& { return s.soft_terminal_lin; }},
      {"soft_constraints.terminal_speed_quad_s2pm2", "s^2/m^2", 0.0, 1e9,
       [](S& s) -> auto& { return s.soft_terminal_quad; }},
      {"soft_constraints.initial_relaxation_stages_1", "1", 0, 400, [](S& s) -> auto& { return s.relax_stages; }},
      {"soft_constraints.initial_relaxation_track_stages_1", "1", 0, 400,
       [](S& s) -> auto& { return s.relax_track_stages; }},
      {"low_speed.kinematic_below_mps", "m/s", 0.0, 20.0, [](S& s) -> auto& { return s.low_speed.v_kinematic_mps; }},
      {"low_speed.dynamic_above_mps", "m/s", 0.0, 30.0, [](S& s) -> auto& { return s.low_speed.v_dynamic_mps; }},
      {"solver.sqp_iterations_1", "1", 1, 100, [](S& s) -> auto& { return s.sqp.max_iterations; }},
      {"solver.sqp_iterations_low_speed_1", "1", 1, 100, [](S& s) -> auto& { return s.sqp_iterations_low_speed; }},
      {"solver.time_limit_s", "s", 1e-4, 1.0, [](S& s) -> auto& { return s.sqp.time_limit_s; }},
      {"solver.computation_delay_s", "s", 0.0, 1.0, [](S& s) -> auto& { return s.computation_delay_s; }},
      {"solver.hessian_floor_1", "1", 0.0, 1e6, [](S& s) -> auto& { return s.sqp.hessian_floor; }},
      {"solver.qp_iterations_1", "1", 1, 1000, [](S& s) -> auto& { return s.sqp.qp.max_iterations; }},
      {"solver.qp_warm_start", [](S& s) -> auto& { return s.sqp.qp.warm_start; }},
      {"solver.step_tolerance_1", "1", 0.0, 1.0, [](S& s) -> auto& { return s.sqp.step_tolerance; }},
      {"solver.constraint_curvature", [](S& s) -> auto& { return s.sqp.constraint_curvature; }},
      {"solver.linearization_threads_1", "1", 1, 16, [](S& s) -> auto& { return s.sqp.linearization_threads; }},
      // one tolerance for stationarity, equality and inequality (copied below)
      {"solver.qp_tolerance_1", "1", 1e-14, 1e-1, [](S& s) -> auto& { return s.sqp.qp.tol_stationarity; }},
      {"solver.qp_complementarity_tolerance_1", "1", 1e-14, 1e-1,
       [](S& s) -> auto& { return s.sqp.qp.tol_complementarity; }},
      {"solver.reinit_after_failures_1", "1", 1, 1000, [](S& s) -> auto& { return s.reinit_after_failures; }},
  };
  return table;
}

MpcSettings loadMpcSettings(const std::string& path) { return mpcSettingsFrom(core::loadYamlFile(path), path); }

MpcSettings mpcSettingsFrom(const YAML::Node& doc, const std::string& path) {
  core::YamlSection root(doc, path, "");
  MpcSettings s;
  s.sqp.qp = solver::realTimeQpSettings();  // the keys the file does not set
  core::loadSettings(mpcSettingsTable(), root, s);
  s.sqp.qp.tol_equality = s.sqp.qp.tol_inequality = s.sqp.qp.tol_stationarity;
  if (s.low_speed.v_dynamic_mps <= s.low_speed.v_kinematic_mps)
    throw InputError(path, root.lineOf("low_speed"),
                     "low_speed.dynamic_above_mps must exceed low_speed.kinematic_below_mps");
  core::skipSectionsOf(emergencySettingsTable(), root);      // the safety layer's
  core::skipSectionsOf(gripObserverSettingsTable(), root);  // the full stack's grip correction
  root.finish();
  return s;
}

}  // namespace codrive::planning
