#include "simulate_run.hpp"

namespace codrive::app {

void addSimulateOptions(CLI::App* sub, SimulateOptions& o) {
  addRunOptions(sub, o.run);
  sub->add_option("--stack", o.stack,
                  "a stack of --stacks-config: baseline (the paper's baseline), paper (the paper's full stack), "
                  "full (paper with codrive's aids), baseline+aids; or <stack>-<aid> (that stack without one aid)")
      ->capture_default_str();
  sub->add_option("--plant", o.plant, "car (four-wheel simulator) or model (the planning model itself)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, sim::PlantKind>{{"car", sim::PlantKind::kCar},
                                                                               {"model", sim::PlantKind::kModel}}))
      ->default_str("car");
  sub->add_option("--out", o.out, "output directory (created if missing)");
}

StackRun simulate(const SimulateOptions& o) {
  const RunConfig config = loadRunConfigFrom(o.run);
  StackRun r{prepareRaceFrom(config, o.run, o.stack), {}, {}};
  runAndWrite(r, config, o.run, o.plant, o.out);
  if (!o.out.empty()) writeReportOf(o.out);
  return r;
}

}  // namespace codrive::app
