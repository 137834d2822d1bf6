// codrive: command line entry point. Turns errors into the exit-status contract:
// 0 success, 2 bad input (one line "codrive: error: FILE:LINE: what"), 3 failed run.
#include <cstdlib>
#include <iostream>

#include "command.hpp"
#include "core/error.hpp"
#include "version.hpp"

namespace codrive::app {

std::string dataPath(const std::string& relative) {
  const char* env = std::getenv("CODRIVE_DATA_DIR");
  return std::string(env ? env : CODRIVE_DATA_DIR) + "/" + relative;
}
std::string defaultTrackPath() { return dataPath("data/tracks/default_circuit.csv"); }
std::string defaultVehiclePath() { return dataPath("config/vehicle.yaml"); }
report::ReportAssets reportAssets() {
  const char* env = std::getenv("CODRIVE_CHARTJS");
  return {dataPath("data/report"), env ? env : CODRIVE_CHARTJS};
}

}  // namespace codrive::app

int main(int argc, char** argv) {
  using namespace codrive;
  CLI::App root{"codrive: motion planning and control for autonomous racing"};
  root.require_subcommand(1);
  root.set_version_flag("--version", app::versionText(), "print the version and exit");
  app::Action action;
  app::addOptimizeCommand(root, action);
  app::addSimulateCommand(root, action);
  app::addManeuverCommand(root, action);
  app::addCompareCommand(root, action);
  app::addReportCommand(root, action);
  app::addIdentifyCommand(root, action);
  app::addStudyCommand(root, action);
  app::addTracksCommand(root, action);
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "codrive: error: " << e.what() << "\n";
    return 2;
  }
  try {
    return action ? action() : 2;
  } catch (const InputError& e) {
    std::cerr << "codrive: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "codrive: error: " << e.what() << "\n";
    return 3;
  }
}
