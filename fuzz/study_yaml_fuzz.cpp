// config/study.yaml: the perturbation ranges of a Monte Carlo study.
#include "fuzz_input.hpp"
#include "study/study_config.hpp"

namespace {
void run(const std::string& path) { codrive::study::loadStudyConfig(path); }
}  // namespace

CODRIVE_FUZZ_FILE("study.yaml", run)
