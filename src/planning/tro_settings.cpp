#include "planning/tro_settings.hpp"

#include <stdexcept>

#include "core/error.hpp"
#include "core/yaml_strict.hpp"

namespace codrive::planning {

void checkTroSolverName(const std::string& name) {
  if (name != "codrive" && name != "ipopt")
    throw std::invalid_argument("unknown TRO solver '" + name + "' (expected codrive or ipopt)");
}

TroSettings loadTroSettings(const std::string& path) { return troSettingsFrom(core::loadYamlFile(path), path); }

TroSettings troSettingsFrom(const YAML::Node& doc, const std::string& path) {
  core::YamlSection root(doc, path, "");
  TroSettings s;
  {
    auto c = root.section("cost");
    s.weights.r_dfm = c.number("r_dfm_s2pn2", 0.0, 1e3);
    s.weights.r_ddelta = c.number("r_ddelta_s2prad2", 0.0, 1e3);
    s.weights.r_mtv = c.number("r_mtv_pn2m2", 0.0, 1e3);
    s.weights.q_beta = c.number("q_beta_prad2", 0.0, 1e6);
    s.weights.q_n = 0.0;  // TRO has no reference line to follow
    c.finish();
  }
  {
    auto c = root.section("limits");
    s.vx_min_mps = c.number("vx_min_mps", 0.1, 100.0);
    c.finish();
  }
  {
    auto c = root.section("integration");
    s.substeps_below_mps = c.number("substeps_below_mps", 0.0, 100.0);
    s.max_substeps = c.integer("max_substeps_1", 1, 64);
    c.finish();
  }
  {
    auto c = root.section("initial_guess");
    s.trim_initial_guess = c.flag("trim");
    c.finish();
  }
  {
    auto c = root.section("solver");
    s.solver = c.text("name");
    try {
      checkTroSolverName(s.solver);
    } catch (const std::invalid_argument& e) {
      throw InputError(path, c.lineOf("name"), std::string("solver.name: ") + e.what());
    }
    s.ipopt_fallback = c.flag("ipopt_fallback");
    {
      auto o = c.section("codrive");
      solver::OcpIpmSettings& ipm = s.ocp_ipm;
      ipm.tolerance = o.number("tolerance_1", 1e-14, 1.0);
      ipm.constraint_tolerance = o.number("constraint_tolerance_1", 1e-14, 1.0);
      ipm.acceptable_tolerance = o.number("acceptable_tolerance_1", 1e-14, 1.0);
      ipm.acceptable_iterations = o.integer("acceptable_iterations_1", 1, 1000);
      ipm.max_iterations = o.integer("max_iterations_1", 1, 100000);
      ipm.max_time_s = o.number("max_time_s", 0.01, 1e6);
      ipm.mu_init = o.number("mu_init_1", 1e-12, 1e3);
      ipm.bound_push = o.number("bound_push_1", 1e-12, 0.5);
      ipm.bound_relax = o.number("bound_relax_1", 0.0, 1e-2);
      ipm.threads = o.integer("threads_1", 1, 256);
      ipm.print_level = o.integer("print_level_1", 0, 1);
      o.finish();
    }
    {
      auto o = c.section("ipopt");
      solver::IpoptSettings& ip = s.ipopt;
      ip.tolerance = o.number("tolerance_1", 1e-14, 1.0);
      ip.constraint_tolerance = o.number("constraint_tolerance_1", 1e-14, 1.0);
      ip.max_iterations = o.integer("max_iterations_1", 1, 100000);
      ip.max_cpu_time_s = o.number("max_cpu_time_s", 0.01, 1e6);
      ip.threads = o.integer("threads_1", 1, 256);
      ip.print_level = o.integer("print_level_1", 0, 12);
      o.finish();
    }
    c.finish();
  }
  root.finish();
  return s;
}

}  // namespace codrive::planning
