// codrive identify: identifies the planning model of a vehicle, from manoeuvres driven on the
// vehicle file's four-wheel plant with its estimator in the loop (a simulated test day), or from
// logs a car recorded; writes DIR/vehicle.yaml (the input file with the identified planning
// values) and DIR/identify.json, and for driven manoeuvres their logs DIR/logs/NAME.csv as the
// car records them (readable again with --log; the plant's truth in true_* columns, never read).
// Exit 3 (outputs written) when the fit fails or the identified model predicts the held-back
// drive worse than the vehicle file's own model.
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "core/error.hpp"
#include "core/yaml_strict.hpp"
#include "identify/car_plant.hpp"
#include "identify/column_map.hpp"
#include "identify/identify.hpp"
#include "identify/log_csv.hpp"
#include "identify/vehicle_yaml_patch.hpp"
#include "model/vehicle_params.hpp"
#include "report/output_file.hpp"
#include "sim/car/car_params.hpp"

namespace codrive::app {
namespace {

struct IdentifyOptions {
  std::string vehicle;
  std::vector<std::string> logs;
  std::string columns;
  std::string noise = "on";
  std::uint64_t seed = 1;
  std::string out;
};

std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A driven manoeuvre as the car's logger writes it (codrive identify --log reads it back): the
/// clock, the estimate and its stamp, the commanded F_M and M_tv; the plant's truth in true_*.
void writeDriveLog(const identify::DriveLog& log, const std::string& path) {
  std::ofstream out = report::openOutput(path);
  out.precision(9);
  out << "t_s,t_est_s,vx_mps,vy_mps,r_radps,ax_mps2,ay_mps2,delta_rad,fm_n,mtv_nm,"
         "true_vx_mps,true_vy_mps,true_r_radps,true_ax_mps2,true_ay_mps2,true_delta_rad,true_fm_n,true_mtv_nm\n";
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    const identify::LogSample& s = log.rows[i];
    const identify::LogSample& t = i < log.truth.size() ? log.truth[i] : s;
    out << s.clock_s << ',' << s.t_s << ',' << s.vx_mps << ',' << s.vy_mps << ',' << s.r_radps << ',' << s.ax_mps2
        << ',' << s.ay_mps2 << ',' << s.delta_rad << ',' << s.fm_n << ',' << s.mtv_nm << ',' << t.vx_mps << ','
        << t.vy_mps << ',' << t.r_radps << ',' << t.ax_mps2 << ',' << t.ay_mps2 << ',' << t.delta_rad << ',' << t.fm_n
        << ',' << t.mtv_nm << '\n';
  }
}

nlohmann::json errorJson(const identify::PredictionError& e) {
  return {{"vy_rms_mps", e.vy_rms_mps}, {"r_rms_radps", e.r_rms_radps}, {"samples", e.samples},
          {"finite", e.finite},         {"score", e.score()}};
}

nlohmann::json resultJson(const identify::Identification& id, const model::VehicleParams& base,
                          const IdentifyOptions& o, const identify::FitSettings& settings, double wall_s) {
  nlohmann::json j;
  j["vehicle"] = o.vehicle;
  j["source"] = o.logs.empty() ? "maneuvers" : "logs";
  if (o.logs.empty()) j["maneuvers"] = {{"noise", o.noise}, {"seed", o.seed}};
  if (!o.columns.empty()) j["columns"] = o.columns;
  nlohmann::json params = nlohmann::json::object();
  for (const identify::ParameterEstimate& e : id.fit.parameters) {
    params[e.name] = {{"value", e.value},
                      {"ci95", {e.value - e.ci95_half, e.value + e.ci95_half}},
                      {"unit", e.unit},
                      {"identified", e.identified},
                      {"at_bound", e.at_bound}};
    if (!e.identified) params[e.name]["reason"] = e.reason;
  }
  j["parameters"] = params;
  j["measured"] = {{"chassis.mass_kg", base.mass_kg}, {"chassis.lf_m", base.lf_m}, {"chassis.lr_m", base.lr_m},
                   {"chassis.wheel_radius_m", base.wheel_radius_m}, {"chassis.track_width_m", base.track_width_m}};
  nlohmann::json fit = nlohmann::json::object();
  for (const identify::FitResidual& r : id.fit.residuals) {
    std::string key = r.source;
    for (int k = 2; fit.contains(key); ++k) key = r.source + "#" + std::to_string(k);
    fit[key] = {{"lateral_rows", r.lateral_rows}, {"r_rms_radps", r.r_rms_radps}, {"ay_rms_mps2", r.ay_rms_mps2},
                {"vy_rms_mps", r.vy_rms_mps},     {"longitudinal_rows", r.longitudinal_rows},
                {"longitudinal_rms_n", r.longitudinal_rms_n}};
  }
  j["fit"] = fit;
  j["solver"] = {{"method", "output error, multiple shooting over windows with free initial v_y, r and v_y offset; "
                            "Huber-weighted block Levenberg-Marquardt (tyres, lift, yaw inertia); Huber-weighted "
                            "linear least squares (drag, rolling resistance); ci95 per-window cluster-robust"},
                 {"status", identify::toString(id.fit.lm_status)},
                 {"iterations", id.fit.lm_iterations},
                 {"windows", id.fit.windows},
                 {"window_s", settings.window_s},
                 {"max_relative_ci95", settings.max_relative_ci95},
                 {"residual_scales", {{"r_radps", id.fit.r_scale_radps},
                                      {"ay_mps2", id.fit.ay_scale_mps2},
                                      {"vy_mps", id.fit.vy_scale_mps}}}};
  const identify::Validation& v = id.validation;
  if (v.available)
    j["validation"] = {{"available", true},
                       {"source", v.source},
                       {"identified", errorJson(v.identified)},
                       {"nominal", errorJson(v.nominal)},
                       {"accepted", !v.worseThanNominal()}};
  else
    j["validation"] = {{"available", false}, {"reason", v.reason}};
  j["wall_time_s"] = wall_s;
  return j;
}

std::string headerComment(const identify::Identification& id, const IdentifyOptions& o) {
  std::ostringstream h;
  h << "Planning sections (tyre, aero, chassis.yaw_inertia_kgm2) identified by `codrive identify` from "
    << (o.logs.empty() ? "manoeuvres driven on this file's sim: plant, estimator in the loop (noise " + o.noise +
                             ", seed " + std::to_string(o.seed) + "): "
                       : std::string("logs: "));
  for (std::size_t i = 0; i < id.fit_sources.size(); ++i) h << (i ? ", " : "") << id.fit_sources[i];
  h << "\n";
  if (id.validation.available) h << "validated on the held-back " << id.validation.source << "\n";
  h << "(input file: " << o.vehicle << "; see identify.json for the confidence intervals)\n";
  return h.str();
}

void printResult(const identify::Identification& id) {
  for (const identify::ParameterEstimate& e : id.fit.parameters) {
    std::cerr << "codrive identify: " << e.name << " = " << e.value;
    if (e.identified) std::cerr << " +- " << e.ci95_half << " " << e.unit;
    else std::cerr << " " << e.unit << ": not identified, the input's value kept (" << e.reason << ")";
    std::cerr << "\n";
    if (e.at_bound) std::cerr << "codrive identify: warning: " << e.name << " is at its bound\n";
  }
  const identify::Validation& v = id.validation;
  if (v.available)
    std::cerr << "codrive identify: validation on " << v.source << ": identified model v_y RMS "
              << v.identified.vy_rms_mps << " m/s, r RMS " << v.identified.r_rms_radps
              << " rad/s; the input's model v_y RMS " << v.nominal.vy_rms_mps << " m/s, r RMS "
              << v.nominal.r_rms_radps << " rad/s\n";
  else
    std::cerr << "codrive identify: validation not available: " << v.reason << "\n";
}

int runIdentify(const IdentifyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // the vehicle file read once: the planning model to start from, the simulated car, the patch
  const std::string vehicle_text = readWhole(o.vehicle);
  const YAML::Node vehicle_doc = core::parseYamlText(vehicle_text, o.vehicle);
  const model::VehicleParams base = model::vehicleParamsFrom(vehicle_doc, o.vehicle);
  const identify::TorqueConversion conversion{base.wheel_radius_m, base.track_width_m};
  identify::FitSettings settings;
  settings.threads = 2;
  report::ensureDirectory(o.out);

  identify::Identification id;
  if (o.logs.empty()) {
    // the simulated test day: the plant and its estimator come from the vehicle file's sim: section
    const sim::CarParams car = sim::carParamsFrom(vehicle_doc, o.vehicle);
    identify::CarPlant plant(car, conversion, identify::EstimatorSetup{o.noise == "on", o.seed});
    const identify::ManeuverLogs logs = identify::driveIdentificationManeuvers(plant);
    id = identify::identifyPlanningModel(logs.fit, logs.validation, base, settings);
    report::ensureDirectory(o.out + "/logs");
    for (const identify::DriveLog& l : logs.fit) writeDriveLog(l, o.out + "/logs/" + l.name + ".csv");
    writeDriveLog(logs.validation, o.out + "/logs/" + logs.validation.name + ".csv");
  } else {
    const identify::ColumnMap columns = o.columns.empty() ? identify::ColumnMap{} : identify::readColumnMap(o.columns);
    std::vector<identify::DriveLog> logs;
    for (const std::string& path : o.logs)
      for (identify::DriveLog& l : identify::readDriveLogCsv(path, conversion, columns)) logs.push_back(std::move(l));
    std::optional<identify::DriveLog> held_back;
    if (logs.size() >= 2) {
      held_back = logs.back();
      logs.pop_back();
    }
    identify::checkExcitation(logs);
    id = identify::identifyPlanningModel(logs, held_back, base, settings);
    if (!held_back) id.validation.reason = "needs at least 2 logs (the last one is held back)";
  }

  std::map<std::string, double> values;
  // every value of the fitted model (one not identified is the input's)
  for (const identify::ParameterEstimate& e : id.fit.parameters) values[e.name] = e.value;
  const std::string yaml_path = o.out + "/vehicle.yaml";
  report::openOutput(yaml_path) << identify::patchVehicleYaml(vehicle_text, values, headerComment(id, o),
                                                               o.vehicle);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report::openOutput(o.out + "/identify.json") << resultJson(id, base, o, settings, wall_s).dump(2) << '\n';
  printResult(id);
  std::cerr << "codrive identify: " << wall_s << " s\n";

  // The result must be a vehicle file both loaders accept; a failure here is a failed run.
  try {
    model::loadVehicleParams(yaml_path);
    sim::loadCarParams(yaml_path);
  } catch (const InputError& e) {
    std::cerr << "codrive: error: the identified vehicle file does not load: " << e.what() << "\n";
    return 3;
  }
  if (!id.fit.ok()) {
    std::cerr << "codrive: error: the lateral fit failed (" << identify::toString(id.fit.lm_status)
              << "); the input's values were kept\n";
    return 3;
  }
  if (id.validation.worseThanNominal()) {
    const identify::Validation& v = id.validation;
    std::cerr << "codrive: error: refused: the identified model predicts the held-back " << v.source
              << " worse than the input's model (r RMS " << v.identified.r_rms_radps << " against "
              << v.nominal.r_rms_radps << " rad/s, v_y RMS " << v.identified.vy_rms_mps << " against "
              << v.nominal.vy_rms_mps << " m/s); " << yaml_path << " is written for inspection only\n";
    return 3;
  }
  return 0;
}

}  // namespace

void addIdentifyCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand(
      "identify", "identify the planning model from manoeuvres on the vehicle's plant or from logs");
  auto o = std::make_shared<IdentifyOptions>();
  sub->add_option("--vehicle", o->vehicle, "vehicle file: its planning sections are the starting values, the "
                                           "measured chassis and the model to beat; without --log its sim: plant "
                                           "is driven")
      ->required();
  sub->add_option("--log", o->logs, "recorded log CSV(s) to fit instead of driving manoeuvres (the last of "
                                    "two or more is held back for validation) (default: none, the manoeuvres "
                                    "are driven)");
  sub->add_option("--columns", o->columns, "column map YAML: the logs' column names, units and signs (default: "
                                           "codrive's own names)");
  sub->add_option("--noise", o->noise, "driven manoeuvres: the estimator's noise and bias on|off")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "driven manoeuvres: the estimator's noise seed")->capture_default_str();
  sub->add_option("--out", o->out, "output directory (created if missing)")->required();
  sub->callback([&action, o] { action = [o] { return runIdentify(*o); }; });
}

}  // namespace codrive::app
