#include "data_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace codrive::app {

namespace {

namespace fs = std::filesystem;

/// The data installed with the running program (PREFIX/share/codrive for PREFIX/bin/codrive),
/// wherever that prefix is; empty for the build tree's program and for any other program (python3
/// with the module): those read the source tree.
std::string installedDataDir() {
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (error || program.filename() != "codrive") return "";
  const fs::path dir = (program.parent_path() / CODRIVE_DATA_FROM_BINDIR).lexically_normal();
  return fs::is_directory(dir / "config", error) ? dir.string() : "";
}

}  // namespace

std::string dataPath(const std::string& relative) {
  static const std::string installed = installedDataDir();
  const char* env = std::getenv("CODRIVE_DATA_DIR");
  const std::string dir = env ? env : !installed.empty() ? installed : CODRIVE_DATA_DIR;
  return dir + "/" + relative;
}
std::string defaultTrackPath() { return dataPath("data/tracks/default_circuit.csv"); }
std::string defaultVehiclePath() { return dataPath("config/vehicle.yaml"); }
report::ReportAssets reportAssets() {
  const char* env = std::getenv("CODRIVE_CHARTJS");
  return {dataPath("data/report"), env ? env : CODRIVE_CHARTJS};
}

}  // namespace codrive::app
