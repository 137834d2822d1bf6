// codrive identify: identifies the planning model of a vehicle file's plant, from manoeuvres
// driven on the four-wheel simulator or from recorded logs; writes DIR/vehicle.yaml (the input
// file with the identified planning values) and DIR/identify.json, and for driven manoeuvres
// their logs DIR/logs/NAME.csv (readable again with --log).
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "core/error.hpp"
#include "identify/car_plant.hpp"
#include "identify/identify.hpp"
#include "identify/log_csv.hpp"
#include "identify/maneuvers.hpp"
#include "identify/vehicle_yaml_patch.hpp"
#include "model/vehicle_params.hpp"
#include "report/output_file.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::app {
namespace {

struct IdentifyOptions {
  std::string vehicle;
  std::vector<std::string> logs;
  std::string out;
};

std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A driven manoeuvre as a log codrive identify --log reads back (fm_n / mtv_nm convention).
void writeDriveLog(const identify::DriveLog& log, const std::string& path) {
  std::ofstream out = report::openOutput(path);
  out.precision(9);
  out << "t_s,vx_mps,vy_mps,r_radps,ax_mps2,ay_mps2,delta_rad,fm_n,mtv_nm\n";
  for (const identify::LogSample& s : log.rows)
    out << s.t_s << ',' << s.vx_mps << ',' << s.vy_mps << ',' << s.r_radps << ',' << s.ax_mps2 << ',' << s.ay_mps2
        << ',' << s.delta_rad << ',' << s.fm_n << ',' << s.mtv_nm << '\n';
}

nlohmann::json errorJson(const identify::PredictionError& e) {
  return {{"vy_rms_mps", e.vy_rms_mps}, {"r_rms_radps", e.r_rms_radps}, {"samples", e.samples}, {"finite", e.finite}};
}

nlohmann::json resultJson(const identify::Identification& id, const model::VehicleParams& base,
                          const IdentifyOptions& o, double wall_s) {
  nlohmann::json j;
  j["vehicle"] = o.vehicle;
  j["source"] = o.logs.empty() ? "maneuvers" : "logs";
  nlohmann::json params = nlohmann::json::object();
  for (const identify::ParameterEstimate& e : id.fit.parameters)
    params[e.name] = {{"value", e.value},
                      {"ci95", {e.value - e.ci95_half, e.value + e.ci95_half}},
                      {"unit", e.unit},
                      {"identified", e.identified},
                      {"at_bound", e.at_bound}};
  j["parameters"] = params;
  j["measured"] = {{"chassis.mass_kg", base.mass_kg}, {"chassis.lf_m", base.lf_m}, {"chassis.lr_m", base.lr_m},
                   {"chassis.wheel_radius_m", base.wheel_radius_m}, {"chassis.track_width_m", base.track_width_m}};
  nlohmann::json fit = nlohmann::json::object();
  for (const identify::FitResidual& r : id.fit.residuals) {
    std::string key = r.source;
    for (int k = 2; fit.contains(key); ++k) key = r.source + "#" + std::to_string(k);
    fit[key] = {{"rows", r.rows}, {"lateral_rms_n", r.lateral_rms_n}, {"yaw_rms_nm", r.yaw_rms_nm},
                {"longitudinal_rms_n", r.longitudinal_rms_n}};
  }
  j["fit"] = fit;
  j["solver"] = {{"method", "equation error; Levenberg-Marquardt (tyres, lift, yaw inertia), linear least squares "
                            "(drag, rolling resistance)"},
                 {"status", identify::toString(id.fit.lm_status)},
                 {"iterations", id.fit.lm_iterations}};
  const identify::Validation& v = id.validation;
  if (v.available)
    j["validation"] = {{"available", true}, {"source", v.source}, {"identified", errorJson(v.identified)},
                       {"nominal", errorJson(v.nominal)}};
  else
    j["validation"] = {{"available", false}, {"reason", v.reason}};
  j["wall_time_s"] = wall_s;
  return j;
}

std::string headerComment(const identify::Identification& id, const IdentifyOptions& o) {
  std::ostringstream h;
  h << "Planning sections (tyre, aero, chassis.yaw_inertia_kgm2) identified by `codrive identify` from the\n"
    << (o.logs.empty() ? "manoeuvres driven on this file's sim: plant: " : "logs: ");
  for (std::size_t i = 0; i < id.fit_sources.size(); ++i) h << (i ? ", " : "") << id.fit_sources[i];
  h << "\n";
  if (id.validation.available) h << "validated on the held-back " << id.validation.source << "\n";
  h << "(input file: " << o.vehicle << "; see identify.json for the confidence intervals)\n";
  return h.str();
}

int runIdentify(const IdentifyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const model::VehicleParams base = model::loadVehicleParams(o.vehicle);
  const sim::CarParams car = sim::loadCarParams(o.vehicle);
  const model::VehicleParams nominal = identify::nominalPlanningModel(base, car);
  const identify::TorqueConversion conversion{base.wheel_radius_m, base.track_width_m};
  report::ensureDirectory(o.out);

  identify::Identification id;
  if (o.logs.empty()) {
    identify::CarPlant plant(car, conversion);
    const std::vector<identify::DriveLog> fit_logs = identify::driveFitManeuvers(plant);
    const identify::DriveLog validation = identify::driveValidationManeuver(plant);
    id = identify::identifyPlanningModel(fit_logs, validation, base, nominal);
    report::ensureDirectory(o.out + "/logs");
    for (const identify::DriveLog& l : fit_logs) writeDriveLog(l, o.out + "/logs/" + l.name + ".csv");
    writeDriveLog(validation, o.out + "/logs/" + validation.name + ".csv");
  } else {
    std::vector<identify::DriveLog> logs;
    for (const std::string& path : o.logs) logs.push_back(identify::readDriveLogCsv(path, conversion));
    std::optional<identify::DriveLog> held_back;
    if (logs.size() >= 2) {
      held_back = logs.back();
      logs.pop_back();
    }
    identify::checkExcitation(logs);
    id = identify::identifyPlanningModel(logs, held_back, base, nominal);
    if (!held_back) id.validation.reason = "needs at least 2 logs (the last one is held back)";
  }

  std::map<std::string, double> values;
  // every value of the fitted model (one not identified is the input's)
  for (const identify::ParameterEstimate& e : id.fit.parameters) values[e.name] = e.value;
  const std::string yaml_path = o.out + "/vehicle.yaml";
  report::openOutput(yaml_path) << identify::patchVehicleYaml(readWhole(o.vehicle), values, headerComment(id, o),
                                                               o.vehicle);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report::openOutput(o.out + "/identify.json") << resultJson(id, base, o, wall_s).dump(2) << '\n';

  for (const identify::ParameterEstimate& e : id.fit.parameters)
    std::cerr << "codrive identify: " << e.name << " = " << e.value << " +- " << e.ci95_half << " " << e.unit
              << (e.identified ? "" : " (not identifiable from the data: input value kept)") << (e.at_bound ? " (at its bound)" : "") << "\n";
  if (id.validation.available)
    std::cerr << "codrive identify: validation on " << id.validation.source << ": v_y RMS "
              << id.validation.identified.vy_rms_mps << " m/s, r RMS " << id.validation.identified.r_rms_radps
              << " rad/s (nominal model " << id.validation.nominal.vy_rms_mps << " m/s, "
              << id.validation.nominal.r_rms_radps << " rad/s)\n";
  else
    std::cerr << "codrive identify: validation not available: " << id.validation.reason << "\n";
  std::cerr << "codrive identify: " << wall_s << " s\n";

  // The result must be a vehicle file both loaders accept; a failure here is a failed run.
  try {
    model::loadVehicleParams(yaml_path);
    sim::loadCarParams(yaml_path);
  } catch (const InputError& e) {
    std::cerr << "codrive: error: the identified vehicle file does not load: " << e.what() << "\n";
    return 3;
  }
  if (!(id.fit.lm_status == identify::LmStatus::kConverged || id.fit.lm_status == identify::LmStatus::kMaxIterations)) {
    std::cerr << "codrive: error: the tyre fit failed (" << identify::toString(id.fit.lm_status)
              << "); the starting values were kept\n";
    return 3;
  }
  return 0;
}

}  // namespace

void addIdentifyCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand(
      "identify", "identify the planning model from manoeuvres on the vehicle's plant or from logs");
  auto o = std::make_shared<IdentifyOptions>();
  sub->add_option("--vehicle", o->vehicle, "vehicle file: its sim: plant is driven, its planning sections are "
                                           "the starting values and the measured chassis")
      ->required();
  sub->add_option("--log", o->logs, "recorded log CSV(s) to fit instead of driving manoeuvres (the last of "
                                    "two or more is held back for validation) (default: none, the manoeuvres "
                                    "are driven)");
  sub->add_option("--out", o->out, "output directory (created if missing)")->required();
  sub->callback([&action, o] { action = [o] { return runIdentify(*o); }; });
}

}  // namespace codrive::app
