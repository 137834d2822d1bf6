#pragma once
// Identification of the planning model: fit on some drives, validate on a held-back one against
// the model the team had before, the vehicle file's own planning sections ("nominal"). Reads
// only what the car logged; never the plant's truth or its sim: section. Free of I/O; the
// command line reads logs and writes the results.
#include <optional>
#include <string>
#include <vector>

#include "identify/model_fit.hpp"
#include "identify/open_loop.hpp"
#include "identify/plant.hpp"

namespace codrive::identify {

struct Validation {
  bool available = false;
  std::string reason;            ///< why not, when not available
  std::string source;            ///< the held-back manoeuvre or log
  PredictionError identified;
  PredictionError nominal;
  /// The identified model predicts the held-back drive significantly worse than the nominal
  /// one (open_loop.hpp): refused.
  bool worseThanNominal() const { return available && significantlyWorse(identified, nominal); }
};

struct Identification {
  ModelFit fit;
  Validation validation;
  std::vector<std::string> fit_sources;
};

/// Fits on `fit_logs` from `base` (measured chassis, starting values, the nominal model),
/// validates on `held_back`.
Identification identifyPlanningModel(const std::vector<DriveLog>& fit_logs, const std::optional<DriveLog>& held_back,
                                     const model::VehicleParams& base, const FitSettings& settings = {});

/// The fit manoeuvres and the validation manoeuvre as driven on a plant.
struct ManeuverLogs {
  std::vector<DriveLog> fit;
  DriveLog validation;
};
ManeuverLogs driveIdentificationManeuvers(Plant& plant);

/// Drives the manoeuvres on `plant` and identifies.
Identification identifyFromManeuvers(Plant& plant, const model::VehicleParams& base, const FitSettings& settings = {});

}  // namespace codrive::identify
