#include "planning/mpc_settings.hpp"

#include "core/error.hpp"
#include "core/yaml_strict.hpp"
#include "solver/qp/qp_settings.hpp"

namespace codrive::planning {

MpcSettings loadMpcSettings(const std::string& path) { return mpcSettingsFrom(core::loadYamlFile(path), path); }

MpcSettings mpcSettingsFrom(const YAML::Node& doc, const std::string& path) {
  core::YamlSection root(doc, path, "");
  MpcSettings s;
  {
    auto h = root.section("horizon");
    s.horizon = h.integer("stages_1", 2, 400);
    s.rate_hz = h.number("rate_hz", 1.0, 1000.0);
    s.time_scaling = h.number("time_scaling_1", 0.1, 10.0);
    s.rk2_substeps = h.integer("rk2_substeps_1", 1, 20);
    s.rk2_substeps_below_mps = h.number("rk2_substeps_below_mps", 0.0, 1e3);
    s.terminal_n_band_m = h.number("terminal_n_band_m", 0.0, 100.0);
    h.finish();
  }
  {
    auto c = root.section("cost");
    s.weights.r_dfm = c.number("r_dfm_s2pn2", 0.0, 1e3);
    s.weights.r_ddelta = c.number("r_ddelta_s2prad2", 0.0, 1e3);
    s.weights.r_mtv = c.number("r_mtv_pn2m2", 0.0, 1e3);
    s.weights.q_beta = c.number("q_beta_prad2", 0.0, 1e6);
    s.weights.q_n = c.number("q_n_pm2", 0.0, 1e6);
    c.finish();
  }
  {
    auto c = root.section("soft_constraints");
    s.soft_track_lin = c.number("track_lin_pm", 0.0, 1e9);
    s.soft_track_quad = c.number("track_quad_pm2", 0.0, 1e9);
    s.soft_ellipse_lin = c.number("ellipse_lin_1", 0.0, 1e9);
    s.soft_ellipse_quad = c.number("ellipse_quad_1", 0.0, 1e9);
    s.soft_terminal_lin = c.number("terminal_speed_lin_spm", 0.0, 1e9);
    s.soft_terminal_quad = c.number("terminal_speed_quad_s2pm2", 0.0, 1e9);
    s.relax_stages = c.integer("initial_relaxation_stages_1", 0, 400);
    s.relax_track_stages = c.integer("initial_relaxation_track_stages_1", 0, 400);
    c.finish();
  }
  {
    auto c = root.section("low_speed");
    s.low_speed.v_kinematic_mps = c.number("kinematic_below_mps", 0.0, 20.0);
    s.low_speed.v_dynamic_mps = c.number("dynamic_above_mps", 0.0, 30.0);
    c.finish();
    if (s.low_speed.v_dynamic_mps <= s.low_speed.v_kinematic_mps)
      throw InputError(path, c.line(), "low_speed.dynamic_above_mps must exceed low_speed.kinematic_below_mps");
  }
  {
    auto c = root.section("solver");
    s.sqp.qp = solver::realTimeQpSettings();
    s.sqp.max_iterations = c.integer("sqp_iterations_1", 1, 100);
    s.sqp_iterations_low_speed = c.integer("sqp_iterations_low_speed_1", 1, 100);
    s.sqp.time_limit_s = c.number("time_limit_s", 1e-4, 1.0);
    s.computation_delay_s = c.number("computation_delay_s", 0.0, 1.0);
    s.sqp.hessian_floor = c.number("hessian_floor_1", 0.0, 1e6);
    s.sqp.qp.max_iterations = c.integer("qp_iterations_1", 1, 1000);
    s.sqp.qp.warm_start = c.flag("qp_warm_start");
    s.sqp.step_tolerance = c.number("step_tolerance_1", 0.0, 1.0);
    s.sqp.constraint_curvature = c.flag("constraint_curvature");
    s.sqp.linearization_threads = c.integer("linearization_threads_1", 1, 16);
    s.sqp.qp.tol_stationarity = s.sqp.qp.tol_equality = s.sqp.qp.tol_inequality =
        c.number("qp_tolerance_1", 1e-14, 1e-1);
    s.sqp.qp.tol_complementarity = c.number("qp_complementarity_tolerance_1", 1e-14, 1e-1);
    s.reinit_after_failures = c.integer("reinit_after_failures_1", 1, 1000);
    c.finish();
  }
  root.skip("emergency");      // the safety layer's (loadEmergencySettings)
  root.skip("grip_observer");  // the full stack's grip correction (loadGripObserverSettings)
  root.finish();
  return s;
}

}  // namespace codrive::planning
