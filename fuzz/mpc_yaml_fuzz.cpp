// config/mpc.yaml: MPC-Curv's settings, the safety layer's emergency: section, the grip observer's
// and each stack's planning grip.
#include "fuzz_input.hpp"
#include "planning/emergency_settings.hpp"
#include "planning/grip_observer.hpp"
#include "planning/mpc_settings.hpp"
#include "planning/planning_grip.hpp"

namespace {
void run(const std::string& path) {
  const auto mpc = codrive::planning::loadMpcSettings(path);
  codrive::planning::loadEmergencySettings(path, mpc.reinit_after_failures);
  codrive::planning::loadGripObserverSettings(path);
  codrive::planning::loadPlanningGrip(path);
}
}  // namespace

CODRIVE_FUZZ_FILE("mpc.yaml", run)
