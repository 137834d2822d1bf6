// config/llc.yaml: the full LLC's, the baseline's and the motor controller's gains.
#include "control/llc_config.hpp"
#include "fuzz_input.hpp"

namespace {
void run(const std::string& path) { codrive::control::loadLlcConfig(path); }
}  // namespace

CODRIVE_FUZZ_FILE("llc.yaml", run)
