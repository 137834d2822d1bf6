#pragma once
// Identification of the planning model: fit on some drives, validate on a held-back one
// against the "nominal" planning model (the plant's own nominal figures copied in). Free of
// I/O; the command line reads logs and writes the results.
#include <optional>
#include <string>
#include <vector>

#include "identify/model_fit.hpp"
#include "identify/open_loop.hpp"
#include "identify/plant.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::identify {

struct Validation {
  bool available = false;
  std::string reason;            ///< why not, when not available
  std::string source;            ///< the held-back manoeuvre or log
  PredictionError identified;
  PredictionError nominal;
};

struct Identification {
  ModelFit fit;
  Validation validation;
  std::vector<std::string> fit_sources;
};

/// Fits on `fit_logs` from `base` (measured chassis, starting values), validates on `held_back`.
Identification identifyPlanningModel(const std::vector<DriveLog>& fit_logs, const std::optional<DriveLog>& held_back,
                                     const model::VehicleParams& base, const model::VehicleParams& nominal);

/// `base` with the plant's nominal figures: mass, yaw inertia, the lateral Magic Formula's
/// B, C, D on both axles, lift, drag and rolling resistance.
model::VehicleParams nominalPlanningModel(const model::VehicleParams& base, const sim::CarParams& car);

/// Drives the fit manoeuvres and the validation manoeuvre on `plant` and identifies.
Identification identifyFromManeuvers(Plant& plant, const model::VehicleParams& base,
                                     const model::VehicleParams& nominal);

}  // namespace codrive::identify
