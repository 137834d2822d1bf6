// codrive drive: the car's computer on the wall clock, over DDS (docs/deployment.md).
#include <cstdio>

#include "command.hpp"
#include "drive_run.hpp"

namespace codrive::app {

void addDriveCommand(CLI::App& root, Action& action) {
  auto* sub =
      root.add_subcommand("drive", "run the stack on the wall clock against a car over DDS (the car's computer)");
  auto o = std::make_shared<DriveOptions>();
  addDriveOptions(sub, *o);
  sub->callback([&action, o] {
    action = [o] {
      const nlohmann::json j = drive(*o);
      const auto& mission = j["mission"];
      std::printf("drive: mission %s (%s), %d laps; safety layer: %s\n", mission["state"].get<std::string>().c_str(),
                  mission["cause"].get<std::string>().c_str(), mission["laps"].get<int>(),
                  j["take_over"]["cause"].get<std::string>().c_str());
      return mission["state"] == "finished" ? 0 : 3;
    };
  });
}

}  // namespace codrive::app
