// codrive: command line entry point. Turns errors into the exit-status contract:
// 0 success, 2 bad input (one line "codrive: error: FILE:LINE: what"), 3 failed run.
#include <iostream>

#include "command.hpp"
#include "core/error.hpp"
#include "version.hpp"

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
#if CODRIVE_WITH_DDS
  app::addDriveCommand(root, action);
  app::addPlantCommand(root, action);
  app::addMissionCommand(root, action);
#endif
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
