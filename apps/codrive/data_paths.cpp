#include "data_paths.hpp"

#include <cstdlib>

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
