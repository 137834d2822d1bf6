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

const core::SettingsTable<TroSettings>& troSettingsTable() {
  using S = TroSettings;
  static const core::SettingsTable<S> table = {
      {"cost.r_dfm_s2pn2", "s^2/N^2", 0.0, 1e3, [](S& s) -> auto& { return s.weights.r_dfm; }},
      {"cost.r_ddelta_s2prad2", "s^2/rad^2", 0.0, 1e3, [](S& s) -> auto& { return s.weights.r_ddelta; }},
      {"cost.r_mtv_pn2m2", "1/(N m)^2", 0.0, 1e3, [](S& s) -> auto& { return s.weights.r_mtv; }},
      {"cost.q_beta_prad2", "1/rad^2", 0.0, 1e6, [](S& s) -> auto& { return s.weights.q_beta; }},
      {"limits.vx_min_mps", "m/s", 0.1, 100.0, [](S& s) -> auto& { return s.vx_min_mps; }},
      {"integration.substeps_below_mps", "m/s", 0.0, 100.0, [](S& s) -> auto& { return s.substeps_below_mps; }},
      {"integration.max_substeps_1", "1", 1, 64, [](S& s) -> auto& { return s.max_substeps; }},
      {"initial_guess.trim", [](S& s) -> auto& { return s.trim_initial_guess; }},
      {"solver.name", [](S& s) -> auto& { return s.solver; }},
      {"solver.ipopt_fallback", [](S& s) -> auto& { return s.ipopt_fallback; }},
      {"solver.codrive.tolerance_1", "1", 1e-14, 1.0, [](S& s) -> auto& { return s.ocp_ipm.tolerance; }},
      {"solver.codrive.constraint_tolerance_1", "1", 1e-14, 1.0,
       [](S& s) -> auto& { return s.ocp_ipm.constraint_tolerance; }},
      {"solver.codrive.acceptable_tolerance_1", "1", 1e-14, 1.0,
       [](S& s) -> auto& { return s.ocp_ipm.acceptable_tolerance; }},
      {"solver.codrive.acceptable_iterations_1", "1", 1, 1000,
       [](S& s) -> auto& { return s.ocp_ipm.acceptable_iterations; }},
      {"solver.codrive.max_iterations_1", "1", 1, 100000, [](S& s) -> auto& { return s.ocp_ipm.max_iterations; }},
      {"solver.codrive.max_time_s", "s", 0.01, 1e6, [](S& s) -> auto& { return s.ocp_ipm.max_time_s; }},
      {"solver.codrive.mu_init_1", "1", 1e-12, 1e3, [](S& s) -> auto& { return s.ocp_ipm.mu_init; }},
      {"solver.codrive.bound_push_1", "1", 1e-12, 0.5, [](S& s) -> auto& { return s.ocp_ipm.bound_push; }},
      {"solver.codrive.bound_relax_1", "1", 0.0, 1e-2, [](S& s) -> auto& { return s.ocp_ipm.bound_relax; }},
      {"solver.codrive.threads_1", "1", 1, 256, [](S& s) -> auto& { return s.ocp_ipm.threads; }},
      {"solver.codrive.print_level_1", "1", 0, 1, [](S& s) -> auto& { return s.ocp_ipm.print_level; }},
      {"solver.ipopt.tolerance_1", "1", 1e-14, 1.0, [](S& s) -> auto& { return s.ipopt.tolerance; }},
      {"solver.ipopt.constraint_tolerance_1", "1", 1e-14, 1.0,
       [](S& s) -> auto& { return s.ipopt.constraint_tolerance; }},
      {"solver.ipopt.max_iterations_1", "1", 1, 100000, [](S& s) -> auto& { return s.ipopt.max_iterations; }},
      {"solver.ipopt.max_cpu_time_s", "s", 0.01, 1e6, [](S& s) -> auto& { return s.ipopt.max_cpu_time_s; }},
      {"solver.ipopt.threads_1", "1", 1, 256, [](S& s) -> auto& { return s.ipopt.threads; }},
      {"solver.ipopt.print_level_1", "1", 0, 12, [](S& s) -> auto& { return s.ipopt.print_level; }},
  };
  return table;
}

TroSettings troSettingsFrom(const YAML::Node& doc, const std::string& path) {
  core::YamlSection root(doc, path, "");
  TroSettings s;
  core::loadSettings(troSettingsTable(), root, s);
  s.weights.q_n = 0.0;  // TRO has no reference line to follow
  try {
    checkTroSolverName(s.solver);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, root.section("solver").lineOf("name"), std::string("solver.name: ") + e.what());
  }
  root.finish();
  return s;
}

}  // namespace codrive::planning
