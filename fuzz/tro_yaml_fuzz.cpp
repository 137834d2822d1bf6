// config/tro.yaml: the TRO's cost weights, initial guess and solver settings.
#include "fuzz_input.hpp"
#include "planning/tro_settings.hpp"

namespace {
void run(const std::string& path) { codrive::planning::loadTroSettings(path); }
}  // namespace

CODRIVE_FUZZ_FILE("tro.yaml", run)
