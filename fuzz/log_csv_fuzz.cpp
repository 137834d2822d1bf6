// Identification drive logs: the reader and the excitation check on what it accepts.
#include "fuzz_input.hpp"
#include "identify/log_csv.hpp"

namespace {
void run(const std::string& path) {
  using namespace codrive::identify;
  const DriveLog log = readDriveLogCsv(path, TorqueConversion{});
  checkExcitation({log});
}
}  // namespace

CODRIVE_FUZZ_FILE("log.csv", run)
