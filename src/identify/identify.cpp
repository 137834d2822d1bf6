#include "identify/identify.hpp"

#include "identify/maneuvers.hpp"

namespace codrive::identify {

model::VehicleParams nominalPlanningModel(const model::VehicleParams& base, const sim::CarParams& car) {
  model::VehicleParams p = base;
  p.mass_kg = car.chassis.mass_kg;
  p.yaw_inertia_kgm2 = car.chassis.yaw_inertia_kgm2;
  const sim::MagicFormulaParams& mf = car.tyre.lateral;
  p.tyre_front = p.tyre_rear = {mf.b_1, mf.c_1, mf.d_1};
  p.lift_coeff_ns2pm2 = car.aero.lift_coeff_ns2pm2;
  p.drag_coeff_ns2pm2 = car.aero.drag_coeff_ns2pm2;
  p.rolling_resistance_n = car.aero.rolling_resistance_n;
  return p;
}

Identification identifyPlanningModel(const std::vector<DriveLog>& fit_logs, const std::optional<DriveLog>& held_back,
                                     const model::VehicleParams& base, const model::VehicleParams& nominal) {
  Identification out;
  out.fit = fitPlanningModel(fit_logs, base);
  for (const DriveLog& l : fit_logs) out.fit_sources.push_back(l.name);
  if (!held_back) {
    out.validation.reason = "needs a held-back manoeuvre or a second log";
    return out;
  }
  out.validation.available = true;
  out.validation.source = held_back->name;
  out.validation.identified = predictOpenLoop(out.fit.params, *held_back);
  out.validation.nominal = predictOpenLoop(nominal, *held_back);
  return out;
}

Identification identifyFromManeuvers(Plant& plant, const model::VehicleParams& base,
                                     const model::VehicleParams& nominal) {
  const std::vector<DriveLog> fit_logs = driveFitManeuvers(plant);
  const DriveLog validation = driveValidationManeuver(plant);
  return identifyPlanningModel(fit_logs, validation, base, nominal);
}

}  // namespace codrive::identify
