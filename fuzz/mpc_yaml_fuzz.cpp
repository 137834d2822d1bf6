// config/mpc.yaml: MPC-Curv's settings and the safety layer's emergency: section.
#include "fuzz_input.hpp"
#include "planning/emergency_settings.hpp"
#include "planning/mpc_settings.hpp"

namespace {
void run(const std::string& path) {
  const auto mpc = codrive::planning::loadMpcSettings(path);
  codrive::planning::loadEmergencySettings(path, mpc.reinit_after_failures);
}
}  // namespace

CODRIVE_FUZZ_FILE("mpc.yaml", run)
