// codrive plant serve: the four-wheel car on the wall clock, over DDS (docs/deployment.md).
#include <cstdio>

#include "command.hpp"
#include "plant_run.hpp"

namespace codrive::app {

void addPlantCommand(CLI::App& root, Action& action) {
  auto* plant = root.add_subcommand("plant", "the simulated car as a process of its own");
  plant->require_subcommand(1);
  auto* sub = plant->add_subcommand("serve", "run the four-wheel car and its estimator on the wall clock over DDS");
  auto o = std::make_shared<PlantServeOptions>();
  addPlantServeOptions(sub, *o);
  sub->callback([&action, o] {
    action = [o] {
      const sim::RunSummary s = servePlant(*o);
      std::printf("plant: %zu laps, best flying lap %.3f s, left track: %s, max excess %.3f m%s%s\n", s.laps.size(),
                  s.best_lap_s, s.left_track ? "yes" : "no", s.max_abs_n_excess_m, s.failure.empty() ? "" : "; ",
                  s.failure.c_str());
      return runStatus(s);
    };
  });
}

}  // namespace codrive::app
