#include "tro_options.hpp"

#include "data_paths.hpp"

namespace codrive::app {

void addTroOptions(CLI::App* sub, TroOptions& o) {
  sub->add_option("--tro-config", o.file, "TRO tuning: cost weights, initial guess, solvers (default: config/tro.yaml)");
  sub->add_option("--solver", o.solver,
                  "TRO's NLP solver: codrive's own interior-point method or Ipopt, the reference (default: the TRO "
                  "tuning's solver.name, codrive as shipped)")
      ->check(CLI::IsMember({"codrive", "ipopt"}));
}

std::string troConfigPath(const TroOptions& o) { return o.file.empty() ? dataPath("config/tro.yaml") : o.file; }

planning::TroSettings loadTro(const TroOptions& o) {
  planning::TroSettings s = planning::loadTroSettings(troConfigPath(o));
  if (!o.solver.empty()) s.solver = o.solver;
  return s;
}

}  // namespace codrive::app
