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
      ->capture_default_str();
  sub->add_option("--out", o.out, "output directory (created if missing)");
}

StackRun simulate(const SimulateOptions& o) {
  const auto track = std::make_shared<const track::TrackFile>(announceTrack(o.run.tv).file);
  StackRun r{prepareRaceFrom(o.run, o.stack, track), {}};
  r.summary = runAndWrite(r.race, o.run, o.plant, o.out);
  if (!o.out.empty()) writeReportOf(o.out);
  return r;
}

}  // namespace codrive::app
