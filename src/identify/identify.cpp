#include "identify/identify.hpp"

#include "identify/maneuvers.hpp"

namespace codrive::identify {

Identification identifyPlanningModel(const std::vector<DriveLog>& fit_logs, const std::optional<DriveLog>& held_back,
                                     const model::VehicleParams& base, const FitSettings& settings) {
  Identification out;
  out.fit = fitPlanningModel(fit_logs, base, settings);
  for (const DriveLog& l : fit_logs) out.fit_sources.push_back(l.name);
  if (!held_back) {
    out.validation.reason = "needs a held-back manoeuvre or a second log";
    return out;
  }
  out.validation.available = true;
  out.validation.source = held_back->name;
  out.validation.identified = predictOpenLoop(out.fit.params, *held_back);
  out.validation.nominal = predictOpenLoop(base, *held_back);
  return out;
}

ManeuverLogs driveIdentificationManeuvers(Plant& plant) {
  ManeuverLogs logs;
  logs.fit = driveFitManeuvers(plant);
  logs.validation = driveValidationManeuver(plant);
  return logs;
}

Identification identifyFromManeuvers(Plant& plant, const model::VehicleParams& base, const FitSettings& settings) {
  const ManeuverLogs logs = driveIdentificationManeuvers(plant);
  return identifyPlanningModel(logs.fit, logs.validation, base, settings);
}

}  // namespace codrive::identify
