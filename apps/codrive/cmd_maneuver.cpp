// codrive maneuver: the four-wheel simulator alone on a standard test (full-throttle launch,
// constant-radius skidpad, coast-down); writes DIR/maneuver.json (the plant's figures, from its
// true state) and DIR/log.csv (200 Hz, as a car records it: the columns codrive identify reads
// hold what the car's computer had, the estimate of the vehicle file's sensors with noise, seed
// sim::kManeuverSensorSeed; the truth is in the columns prefixed true_; for the skidpad its final
// steady run).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "control/llc_config.hpp"
#include "control/motor_controller.hpp"
#include "control/wheel_geometry.hpp"
#include "core/error.hpp"
#include "report/log_writer.hpp"
#include "sim/car/brake_blend.hpp"
#include "sim/car/car.hpp"
#include "sim/car/car_params.hpp"
#include "sim/car/maneuvers.hpp"

namespace codrive::app {
namespace {

struct ManeuverOptions {
  std::string type;
  std::string vehicle;
  std::string traction_control = "on";
  std::string llc_file;
  std::string out;
};

/// The log.csv columns of a manoeuvre: no track, no MPC, no LLC.
const std::vector<std::string> kManeuverColumns = {
    "t_s",          "t_est_s",           "x_m",               "y_m",               "psi_rad",
    "vx_mps",       "vy_mps",            "r_radps",           "ax_mps2",           "ay_mps2",
    "delta_rad",    "delta_cmd_rad",     "torque_fl_nm",      "torque_fr_nm",      "torque_rl_nm",
    "torque_rr_nm", "slip_fl_1",         "slip_fr_1",         "slip_rl_1",         "slip_rr_1",
    "true_x_m",     "true_y_m",          "true_psi_rad",      "true_vx_mps",       "true_vy_mps",
    "true_r_radps", "true_ax_mps2",      "true_ay_mps2",      "true_delta_rad",    "true_torque_fl_nm",
    "true_torque_fr_nm", "true_torque_rl_nm", "true_torque_rr_nm", "true_slip_fl_1", "true_slip_fr_1",
    "true_slip_rl_1", "true_slip_rr_1"};

/// The wheels as the car's computer sees them: the plant's geometry and wheel radius (what the
/// launch's traction control is given) and the traction control's slip floor.
struct WheelView {
  control::WheelGeometry geometry;
  double radius_m = 0.0, slip_speed_min_mps = 0.0;
  WheelArray groundSpeeds_mps(const VehicleState& e) const {
    return control::wheelGroundSpeeds(e.vx_mps, e.vy_mps, e.r_radps, e.delta_rad, geometry);
  }
};

WheelView wheelView(const sim::CarParams& car, const control::MotorControllerParams& motor) {
  const sim::ChassisParams& c = car.chassis;
  return {{c.lf_m, c.lr_m, 0.5 * (c.track_front_m + c.track_rear_m)}, car.wheels.radius_m, motor.slip_speed_min_mps};
}

/// 200 Hz rows: the estimate the command was made from and the command as sent, beside the
/// true state, the torques at the wheels and the true slip; a restart of the car's clock (the
/// skidpad's next run) starts the log afresh.
class ManeuverLog {
 public:
  explicit ManeuverLog(const WheelView& wheels) : wheels_(wheels) {}
  sim::CarObserver observer() {
    return [this](const sim::Car& car, const VehicleState& est, const ActuatorCommand& sent) {
      if (car.time() < last_t_s_) {
        rows_.clear();
        steps_ = 0;
      }
      last_t_s_ = car.time();
      if (++steps_ % 5 == 0) rows_.push_back(row(car, est, sent));
    };
  }
  void write(const std::string& path) const { report::writeLogCsv(rows_, path, kManeuverColumns); }

 private:
  sim::LogRow row(const sim::Car& car, const VehicleState& est, const ActuatorCommand& sent) const {
    sim::LogRow r{};
    r.t_s = car.time();
    r.t_est_s = est.t_s;
    r.x_m = est.x_m;
    r.y_m = est.y_m;
    r.psi_rad = est.psi_rad;
    r.vx_mps = est.vx_mps;
    r.vy_mps = est.vy_mps;
    r.r_radps = est.r_radps;
    r.ax_mps2 = est.ax_mps2;
    r.ay_mps2 = est.ay_mps2;
    r.delta_rad = est.delta_rad;
    r.delta_cmd_rad = sent.steering_rad;
    r.torque_fl_nm = sent.torque_nm[kFL];
    r.torque_fr_nm = sent.torque_nm[kFR];
    r.torque_rl_nm = sent.torque_nm[kRL];
    r.torque_rr_nm = sent.torque_nm[kRR];
    const WheelArray ground = wheels_.groundSpeeds_mps(est);
    WheelArray slip{};
    for (int i = 0; i < 4; ++i)
      slip[i] = control::wheelSlipRatio_1(est.omega_radps[i], ground[i], wheels_.radius_m, wheels_.slip_speed_min_mps);
    r.slip_fl_1 = slip[kFL];
    r.slip_fr_1 = slip[kFR];
    r.slip_rl_1 = slip[kRL];
    r.slip_rr_1 = slip[kRR];
    const VehicleState truth = car.truth();
    sim::LogTruth& q = r.truth;
    q.setState(truth);
    q.torque_nm = sim::wheelTorque_nm(car.state().motor_torque_nm, car.state().brake_torque_nm,
                                      car.state().omega_radps);
    q.slip_ratio_1 = car.outputs().slip_ratio_1;
    return r;
  }

  WheelView wheels_;
  std::vector<sim::LogRow> rows_;
  long steps_ = 0;
  double last_t_s_ = -1.0;
};

nlohmann::json launch(const sim::CarParams& car, control::MotorControllerParams mp, bool traction_control,
                      bool& ok, ManeuverLog& log) {
  // the LLC file's traction control on the plant's own motors and wheels, on the estimate
  mp.traction_control = true;
  mp.torque_max_nm = car.powertrain.motor_torque_max_nm;
  mp.wheel_radius_m = car.wheels.radius_m;
  control::MotorController tc(mp);
  const WheelView wheels = wheelView(car, mp);
  sim::TorqueFilter filter;
  if (traction_control)
    filter = [&tc, wheels](const WheelArray& request, const VehicleState& est, double dt) {
      return tc.step(request, est.omega_radps, wheels.groundSpeeds_mps(est), dt);
    };
  const sim::LaunchResult r = sim::runLaunch(car, filter, 6.0, log.observer());
  ok = r.reached_100_kmh;
  std::cerr << "codrive maneuver: launch, traction control " << (traction_control ? "on" : "off")
            << ": 0-100 km/h " << (ok ? std::to_string(r.time_0_100_kmh_s) + " s" : "not reached")
            << ", max slip ratio " << r.max_slip_ratio_1 << "\n";
  return {{"time_0_100_kmh_s", r.time_0_100_kmh_s},
          {"max_slip_ratio", r.max_slip_ratio_1},
          {"max_slip_ratio_above_5_mps", r.max_slip_ratio_moving_1},
          {"reached_100_kmh", r.reached_100_kmh},
          {"distance_m", r.distance_m},
          {"max_ax_mps2", r.max_ax_mps2},
          {"traction_control", traction_control},
          {"paper_time_0_100_kmh_s", 2.1}};
}

nlohmann::json skidpad(const sim::CarParams& car, bool& ok, ManeuverLog& log) {
  const sim::SkidpadResult r = sim::runSkidpad(car, {}, log.observer());
  ok = r.speed_mps > 0.0;
  std::cerr << "codrive maneuver: skidpad, radius " << r.radius_m << " m at " << r.speed_mps
            << " m/s: steady lateral acceleration " << r.steady_ay_mps2 << " m/s^2\n";
  return {{"radius_m", r.radius_m},
          {"steady_ay_mps2", r.steady_ay_mps2},
          {"speed_mps", r.speed_mps},
          {"target_radius_m", r.target_radius_m},
          {"path_ay_mps2", r.path_ay_mps2},
          {"tyre_fy_over_mass_mps2", r.tyre_fy_over_mass_mps2},
          {"limit_speed_mps", r.limit_speed_mps},
          {"steering_rad", r.steering_rad},
          {"sideslip_rad", r.sideslip_rad},
          {"max_lateral_error_m", r.max_lateral_error_m}};
}

nlohmann::json coastdown(const sim::CarParams& car, bool& ok, ManeuverLog& log) {
  const sim::CoastdownResult r = sim::runCoastdown(car, 20.0, log.observer());
  ok = r.decel_at_v0_mps2 > 0.0;
  std::cerr << "codrive maneuver: coast-down at " << r.v0_mps << " m/s: " << r.decel_at_v0_mps2
            << " m/s^2 (expected " << r.expected_decel_mps2 << ")\n";
  return {{"v0_mps", r.v0_mps},
          {"decel_at_v0_mps2", r.decel_at_v0_mps2},
          {"expected_decel_mps2", r.expected_decel_mps2},
          {"drag_at_v0_n", r.drag_at_v0_n},
          {"rolling_resistance_n", car.aero.rolling_resistance_n},
          {"equivalent_mass_kg", r.equivalent_mass_kg}};
}

int runManeuver(const ManeuverOptions& o) {
  const std::string vehicle = o.vehicle.empty() ? defaultVehiclePath() : o.vehicle;
  const sim::CarParams car = sim::loadCarParams(vehicle);
  const std::string llc_file = o.llc_file.empty() ? dataPath("config/llc.yaml") : o.llc_file;
  const control::LlcConfig llc = control::loadLlcConfig(llc_file);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (!std::filesystem::is_directory(o.out))
    throw InputError("", 0, "--out: cannot create directory '" + o.out + "'");

  bool ok = false;
  nlohmann::json result;
  ManeuverLog log(wheelView(car, llc.motor));
  if (o.type == "launch") result = launch(car, llc.motor, o.traction_control == "on", ok, log);
  if (o.type == "skidpad") result = skidpad(car, ok, log);
  if (o.type == "coastdown") result = coastdown(car, ok, log);
  log.write(o.out + "/log.csv");
  result["type"] = o.type;
  result["vehicle"] = vehicle;
  if (o.type == "launch") result["llc_config"] = llc_file;

  const std::string path = o.out + "/maneuver.json";
  std::ofstream file(path);
  if (!(file << result.dump(2) << "\n")) throw InputError(path, 0, "cannot write the result");
  if (!ok) {
    std::cerr << "codrive: error: the " << o.type << " maneuver did not complete\n";
    return 3;
  }
  return 0;
}

}  // namespace

void addManeuverCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("maneuver", "run the four-wheel simulator on a standard test");
  auto o = std::make_shared<ManeuverOptions>();
  sub->add_option("--type", o->type, "launch (0-100 km/h), skidpad (constant radius) or coastdown")
      ->required()
      ->check(CLI::IsMember({"launch", "skidpad", "coastdown"}));
  sub->add_option("--vehicle", o->vehicle, "vehicle file: its sim: plant is driven (default: config/vehicle.yaml)");
  sub->add_option("--traction-control", o->traction_control, "launch with traction control on|off")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  sub->add_option("--llc-config", o->llc_file, "traction control tuning of the launch, section motor: "
                                               "(default: config/llc.yaml)");
  sub->add_option("--out", o->out, "output directory (created if missing)")->required();
  sub->callback([&action, o] { action = [o] { return runManeuver(*o); }; });
}

}  // namespace codrive::app
