// codrive optimize: the offline trajectory optimisation (TRO) of a track.
#include <iostream>

#include "command.hpp"
#include "optimize_run.hpp"

namespace codrive::app {

namespace {
int runOptimize(const OptimizeOptions& o) {
  const Optimization r = optimize(o);
  if (!r.line) {
    std::cerr << "codrive: error: trajectory optimisation returned no solution (" << r.tro.status << ")\n";
    return 3;
  }
  if (!r.tro.optimal) {
    std::cerr << "codrive: error: trajectory optimisation did not converge: " << planning::troFailureText(r.tro) << "\n";
    return 3;
  }
  return 0;
}
}  // namespace

void addOptimizeCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("optimize", "offline trajectory optimisation (TRO) of a track");
  auto o = std::make_shared<OptimizeOptions>();
  addOptimizeOptions(sub, *o);
  sub->get_option("--out")->required();
  sub->callback([&action, o] { action = [o] { return runOptimize(*o); }; });
}

}  // namespace codrive::app
