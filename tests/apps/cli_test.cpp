// The command line's contract: exit status 2 and one line `codrive: error: FILE:LINE: ...` for
// bad input, never a crash or a hang; `optimize` writes its three outputs.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/llc_config.hpp"
#include "model/vehicle_params.hpp"
#include "sim/car/car_params.hpp"
#include "support/markdown.hpp"
#include "support/temp_dir.hpp"

namespace {

struct Result {
  int status = -1;
  std::string err;
  std::string out;
};

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// This process's own temporary directory: every file and --out of the tests below is in it.
const codrive::test::TempDir& scratch() {
  static const codrive::test::TempDir dir("cli");
  return dir;
}

std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

/// Runs the codrive binary with arguments (stderr and stdout captured), 120 s limit.
Result run(const std::string& args) {
  const std::string base = scratch().path(testName());
  const std::string cmd = "timeout 120 " + std::string(CODRIVE_BINARY) + " " + args + " >" + base + "_out.txt 2>" +
                          base + "_err.txt";
  const int raw = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.err = readText(base + "_err.txt");
  r.out = readText(base + "_out.txt");
  return r;
}

/// Writes `text` to the temporary directory as this test's file `name`; returns its path.
std::string temp(const std::string& name, const std::string& text) {
  return scratch().write(testName() + "_" + name, text);
}

std::string bundled(const std::string& rel) { return std::string(CODRIVE_DATA_DIR) + "/data/" + rel; }

/// Exit 2 with a single error line that names the file (and the line when given).
void expectBadInput(const std::string& args, const std::string& file, int line = 0) {
  const Result r = run(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("codrive: error: ", 0), 0u) << r.err;
  if (!file.empty()) {
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  }
  if (line > 0) {
    EXPECT_NE(r.err.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << r.err;
  }
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

/// The --out of runs whose output is not looked at.
std::string outOption() { return " --out " + scratch().path("cli_out"); }

TEST(Cli, HelpAndBadOptions) {
  EXPECT_EQ(run("--help").status, 0);
  EXPECT_EQ(run("optimize --help").status, 0);
  EXPECT_EQ(run("simulate --help").status, 0);
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("fly").status, 2);
  EXPECT_EQ(run("optimize --ds -1" + outOption()).status, 2);
  EXPECT_EQ(run("optimize --ds abc" + outOption()).status, 2);
  EXPECT_EQ(run("optimize").status, 2) << "missing --out";
  EXPECT_EQ(run("simulate --stack fast" + outOption()).status, 2);
  EXPECT_EQ(run("simulate --plant bike" + outOption()).status, 2);
  EXPECT_EQ(run("simulate --mpc-delay sometimes" + outOption()).status, 2);
  EXPECT_EQ(run("maneuver --type wheelie" + outOption()).status, 2);
}

TEST(Cli, BadTrackFiles) {
  expectBadInput("optimize --track /nonexistent/track.csv" + outOption(), "/nonexistent/track.csv");
  expectBadInput("optimize --track " + scratch().path() + outOption(), "");
  const std::string header = "# x_m,y_m,w_tr_right_m,w_tr_left_m\n";
  expectBadInput("optimize --track " + temp("empty.csv", "") + outOption(), "empty.csv");
  expectBadInput("optimize --track " + temp("junk.csv", std::string("\x7f" "ELF\x02\x01\x00\x00\xff\xfe", 10)) + outOption(), "junk.csv");
  std::string square = header;
  for (int i = 0; i < 40; ++i) square += std::to_string(10.0 * std::cos(i * 0.157)) + "," + std::to_string(10.0 * std::sin(i * 0.157)) + ",2,2\n";
  expectBadInput("optimize --track " + temp("nonnum.csv", header + "0,0,2,2\n1,abc,2,2\n2,0,2,2\n3,1,2,2\n") + outOption(), "nonnum.csv", 3);
  expectBadInput("optimize --track " + temp("nan.csv", square + "0,nan,2,2\n") + outOption(), "nan.csv", 42);
  expectBadInput("optimize --track " + temp("huge.csv", square + "1e300,0,2,2\n") + outOption(), "huge.csv", 42);
  expectBadInput("optimize --track " + temp("short.csv", square + "1,2\n") + outOption(), "short.csv", 42);
  expectBadInput("optimize --track " + temp("negw.csv", square + "9,1,-2,2\n") + outOption(), "negw.csv", 42);
  expectBadInput("optimize --track " + temp("zerow.csv", square + "9,1,0,2\n") + outOption(), "zerow.csv", 42);
  expectBadInput("optimize --track " + temp("three.csv", header + "0,0,2,2\n10,0,2,2\n5,8,2,2\n") + outOption(), "three.csv");
  std::string eight = header;  // a figure eight crosses itself
  for (int i = 0; i < 80; ++i) {
    const double t = i * 2.0 * M_PI / 80;
    eight += std::to_string(30.0 * std::sin(t)) + "," + std::to_string(15.0 * std::sin(2.0 * t)) + ",1.5,1.5\n";
  }
  expectBadInput("optimize --track " + temp("eight.csv", eight) + outOption(), "eight.csv");
  std::string blue = "tag,x,y\n";
  for (int i = 0; i < 30; ++i) blue += "blue," + std::to_string(10.0 * std::cos(i * 0.21)) + "," + std::to_string(10.0 * std::sin(i * 0.21)) + "\n";
  expectBadInput("optimize --track " + temp("blue.csv", blue) + outOption(), "blue.csv");
}

TEST(Cli, BadVehicleFiles) {
  std::ifstream in(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::string unknown = with("  mass_kg: 190.0", "  mass_kg: 190.0\n  masss_kg: 1.0");
  expectBadInput("optimize --vehicle " + temp("unknown.yaml", unknown) + outOption(), "unknown.yaml");
  const std::string impossible = with("  mass_kg: 190.0", "  mass_kg: -190.0");
  expectBadInput("optimize --vehicle " + temp("neg.yaml", impossible) + outOption(), "neg.yaml");
  expectBadInput("maneuver --type launch --vehicle " + temp("neg2.yaml", with("    mass_kg: 190.0", "    mass_kg: 0")) + outOption(),
                 "neg2.yaml");
}

TEST(Cli, OptimizeWritesTheContractOutputs) {
  const std::string dir = scratch().path("cli_optimize");
  const Result r = run("optimize --track " + bundled("tracks/fsg2019_cones.csv") + " --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"raceline.csv", "raceline_tum.csv", "tro.json"}) EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  std::ifstream csv(dir + "/raceline.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "s_m,x_m,y_m,psi_rad,kappa_radpm,n_m,mu_rad,vx_mps,vy_mps,r_radps,fm_n,delta_rad,dfm_nps,ddelta_radps,mtv_nm,t_s");
  std::ifstream tum(dir + "/raceline_tum.csv");
  std::getline(tum, header);
  EXPECT_EQ(header, "# s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2");
  std::ifstream json(dir + "/tro.json");
  std::string body((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(body.find("\"status\": \"optimal\""), std::string::npos) << body;
  // the settings in effect: the bundled car's planning values, the track's options, the TRO's step
  const nlohmann::json settings = nlohmann::json::parse(body)["settings"];
  const codrive::model::VehicleParams car = codrive::model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  EXPECT_DOUBLE_EQ(settings["vehicle"]["planning"]["friction_ellipse"]["lambda_1"].get<double>(), car.ellipse_lambda);
  EXPECT_DOUBLE_EQ(settings["vehicle"]["planning"]["limits"]["mtv_max_nm"].get<double>(), car.mtv_max_nm);
  EXPECT_DOUBLE_EQ(settings["vehicle"]["planning"]["tyre"]["rear"]["pacejka_b_1"].get<double>(), car.tyre_rear.b_1);
  EXPECT_NE(settings["vehicle"]["file"].get<std::string>().find("config/vehicle.yaml"), std::string::npos);
  EXPECT_NE(settings["track"]["file"].get<std::string>().find("fsg2019_cones.csv"), std::string::npos);
  EXPECT_EQ(settings["track"]["name"], "fsg2019_cones");
  EXPECT_DOUBLE_EQ(settings["track"]["margin_m"].get<double>(), 0.6);
  EXPECT_GT(settings["track"]["length_m"].get<double>(), 250.0);
  EXPECT_DOUBLE_EQ(settings["tro"]["ds_m"].get<double>(), 0.5);
  EXPECT_TRUE(settings["tro"]["vmax_mps"].is_null()) << "no speed limit";
  // the map builder's account of the cone map, and the line's clearance to its cones: positive
  // with the edge margin (the cone's radius and the tracking error)
  const nlohmann::json tro_json = nlohmann::json::parse(body);
  EXPECT_EQ(tro_json["map"]["cones_read"], 155);
  EXPECT_EQ(tro_json["map"]["merged"], 0);
  EXPECT_GT(tro_json["clearance"]["body_to_cone_m"].get<double>(), 0.2);
  EXPECT_GT(tro_json["clearance"]["cone"]["line"].get<int>(), 1);
  EXPECT_TRUE(settings["tro"]["torque_vectoring"].get<bool>());
  EXPECT_DOUBLE_EQ(settings["tro"]["planning_grip_1"].get<double>(), 1.0) << "optimize: the model's own grip";
  // the lap re-integrated by RK4: the Euler lap's time within half a percent
  const nlohmann::json accuracy = nlohmann::json::parse(body)["accuracy"];
  const double lap_s = nlohmann::json::parse(body)["lap_time_s"].get<double>();
  EXPECT_NEAR(accuracy["lap_time_fine_s"].get<double>(), lap_s, 0.005 * lap_s);
  EXPECT_GT(accuracy["max_stage_defect"]["n_m"].get<double>(), 0.0);
  EXPECT_LT(accuracy["max_stage_defect"]["n_m"].get<double>(), 0.1);
  // stages whose Euler step amplifies the lateral modes: none on FSG 2019 at 0.5 m (its slowest
  // stage, about 7 m/s, takes the shipped substeps; without them it is also 0, measured)
  EXPECT_EQ(accuracy["euler_unstable_stages"].get<int>(), 0);
  EXPECT_EQ(settings["tro"]["solver"], "codrive");
  EXPECT_EQ(nlohmann::json::parse(body)["solver"], "codrive");
  EXPECT_NE(settings["tro"]["file"].get<std::string>().find("config/tro.yaml"), std::string::npos);
  EXPECT_DOUBLE_EQ(settings["tro"]["values"]["cost"]["q_beta_prad2"].get<double>(), 1.0);
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

TEST(Cli, TroConfigChoosesTheSolverAndABadOneNamesItsLine) {
  std::ifstream in(std::string(CODRIVE_DATA_DIR) + "/config/tro.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "  name: codrive";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::string ipopt_file = scratch().path("cli_tro_ipopt.yaml");
  std::ofstream(ipopt_file) << text.substr(0, at) + "  name: ipopt" + text.substr(at + key.size());
  const std::string dir = scratch().path("cli_tro_config");
  const std::string circle = " --track circle_r15 --ds 1.0 --out " + dir;
  Result r = run("optimize --tro-config " + ipopt_file + circle);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(readJson(dir + "/tro.json")["solver"], "ipopt") << "the file's solver.name";
  r = run("optimize --tro-config " + ipopt_file + " --solver codrive" + circle);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(readJson(dir + "/tro.json")["solver"], "codrive") << "--solver overrides the file";
  const std::string bad_file = scratch().path("cli_tro_bad.yaml");
  std::ofstream(bad_file) << text.substr(0, at) + "  name: snopt" + text.substr(at + key.size());
  r = run("optimize --tro-config " + bad_file + circle);
  EXPECT_EQ(r.status, 2);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  EXPECT_NE(r.err.find(bad_file + ":" + std::to_string(line) + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("snopt"), std::string::npos) << r.err;
  EXPECT_EQ(run("simulate --tro-config /nonexistent/tro.yaml" + outOption()).status, 2);
}

TEST(Cli, OptimizeWithIpoptRecordsTheSolver) {
  const std::string dir = scratch().path("cli_optimize_ipopt");
  const Result r = run("optimize --track " + bundled("tracks/fsg2019_cones.csv") + " --solver ipopt --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json tro = readJson(dir + "/tro.json");
  EXPECT_EQ(tro["solver"], "ipopt");
  EXPECT_EQ(tro["status"], "optimal");
  EXPECT_EQ(tro["settings"]["tro"]["solver"], "ipopt");
  EXPECT_EQ(run("optimize --solver snopt" + outOption()).status, 2) << "an unknown solver is a usage error";
}

/// summary.json records the plant in effect and every link's latency.
void expectPlantAndDelays(const nlohmann::json& j, const std::string& mpc_mode) {
  ASSERT_TRUE(j.contains("plant") && j["plant"].is_object()) << j.dump(2);
  const nlohmann::json& plant = j["plant"];
  EXPECT_EQ(plant.value("kind", ""), "car");
  for (const char* section : {"chassis", "wheels", "suspension", "aero", "tyre", "powertrain", "brakes", "steering",
                              "sensors", "delays"})
    EXPECT_TRUE(plant.contains(section) && plant[section].is_object()) << section;
  EXPECT_DOUBLE_EQ(plant["chassis"].value("mass_kg", 0.0), 190.0);
  ASSERT_TRUE(j.contains("delays_s") && j["delays_s"].is_object()) << j.dump(2);
  const nlohmann::json& d = j["delays_s"];
  EXPECT_EQ(d.size(), 5u) << d.dump();
  for (const char* key : {"steering", "torque_bus", "sensors", "sensors_unstamped", "mpc_computation"})
    EXPECT_TRUE(d.contains(key) && d[key].is_number()) << key;
  // the same values as the plant's delays section: one place
  EXPECT_DOUBLE_EQ(d.value("steering", -1.0), plant["delays"].value("steering_s", -2.0));
  EXPECT_DOUBLE_EQ(d.value("torque_bus", -1.0), plant["delays"].value("torque_bus_s", -2.0));
  EXPECT_DOUBLE_EQ(d.value("sensors", -1.0), plant["delays"].value("sensors_s", -2.0));
  EXPECT_DOUBLE_EQ(d.value("sensors_unstamped", -1.0), plant["delays"].value("sensors_unstamped_s", -2.0));
  EXPECT_DOUBLE_EQ(d.value("sensors_unstamped", -1.0), 0.005);
  EXPECT_EQ(j.value("mpc_delay_mode", ""), mpc_mode);
  if (mpc_mode == "fixed")
    EXPECT_DOUBLE_EQ(d.value("mpc_computation", -1.0), plant["delays"].value("mpc_computation_s", -2.0));
  else  // the median measured solve time
    EXPECT_NEAR(d.value("mpc_computation", -1.0), 1e-3 * j["mpc"].value("median_ms", -1.0), 1e-12);
}

/// summary.json records the settings in effect: files and the values they held.
void expectRunSettings(const nlohmann::json& j, double ds_m) {
  ASSERT_TRUE(j.contains("settings") && j["settings"].is_object()) << j.dump(2);
  const nlohmann::json& s = j["settings"];
  EXPECT_DOUBLE_EQ(s["tro"]["ds_m"].get<double>(), ds_m);
  EXPECT_DOUBLE_EQ(s["track"]["margin_m"].get<double>(), 0.6);
  EXPECT_NE(s["track"]["file"].get<std::string>().find("default_circuit.csv"), std::string::npos);
  EXPECT_TRUE(s["vehicle"]["planning"]["chassis"].contains("mass_kg"));
  // the file's lambda under its key, the share the stack plans with under its own name
  const codrive::model::VehicleParams car = codrive::model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  const double lambda = s["vehicle"]["planning"]["friction_ellipse"]["lambda_1"].get<double>();
  EXPECT_NEAR(lambda, car.ellipse_lambda, 1e-12);
  EXPECT_NEAR(s["vehicle"]["planned_lambda_1"].get<double>(), lambda * s["stack"]["planning_grip_1"].get<double>(), 1e-12);
  EXPECT_NE(s["mpc"]["file"].get<std::string>().find("config/mpc.yaml"), std::string::npos);
  EXPECT_EQ(s["mpc"]["values"]["horizon"]["stages_1"].get<double>(), 40.0);
  EXPECT_TRUE(s["mpc"]["torque_vectoring"].get<bool>());
  EXPECT_NE(s["llc"]["file"].get<std::string>().find("config/llc.yaml"), std::string::npos);
  const codrive::control::LlcConfig llc = codrive::control::loadLlcConfig(std::string(CODRIVE_DATA_DIR) + "/config/llc.yaml");
  EXPECT_DOUBLE_EQ(s["llc"]["values"]["full"]["yaw_kp_nm_per_radps"].get<double>(), llc.full.yaw.kp_nm_per_radps);
  EXPECT_EQ(s["llc"]["values"]["motor"]["traction_control"], true);
  EXPECT_EQ(s["run"]["stack"], "full");
  EXPECT_EQ(s["run"]["laps"], 1);
}

void expectLogAsRecorded(const std::string& path);

TEST(Cli, SimulateSummaryHasThePlantAndTheDelays) {
  for (const std::string mode : {"fixed", "measured"}) {
    const std::string dir = scratch().path("cli_simulate_") + mode;
    const std::string ds = mode == "fixed" ? "0.5" : "0.75";  // --ds as optimize takes it
    const Result r = run("simulate --laps 1 --ds " + ds + " --mpc-delay " + mode + " --out " + dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = readJson(dir + "/summary.json");
    ASSERT_FALSE(j.is_discarded()) << "summary.json is not JSON";
    expectPlantAndDelays(j, mode);
    expectRunSettings(j, std::stod(ds));
    EXPECT_TRUE(std::filesystem::exists(dir + "/log.csv"));
    if (mode == "fixed") expectLogAsRecorded(dir + "/log.csv");
  }
}

/// log.csv as a car records it: what the car's computer had without a prefix, the truth true_.
void expectLogAsRecorded(const std::string& path) {
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header,
            "t_s,t_est_s,lap,x_m,y_m,psi_rad,vx_mps,vy_mps,r_radps,ax_mps2,ay_mps2,s_m,n_m,mu_rad,target_ax_mps2,"
            "target_r_radps,target_delta_rad,delta_rad,delta_cmd_rad,torque_fl_nm,torque_fr_nm,torque_rl_nm,"
            "torque_rr_nm,yaw_moment_nm,mtv_plan_nm,fm_plan_n,slip_fl_1,slip_fr_1,slip_rl_1,slip_rr_1,emergency,"
            "delay_shift_s,grip_factor_1,lateral_grip_factor_1,true_x_m,true_y_m,true_psi_rad,true_vx_mps,"
            "true_vy_mps,true_r_radps,true_ax_mps2,true_ay_mps2,true_delta_rad,true_s_m,true_n_m,true_mu_rad,"
            "true_excess_m,true_torque_fl_nm,true_torque_fr_nm,true_torque_rl_nm,true_torque_rr_nm,true_slip_fl_1,"
            "true_slip_fr_1,true_slip_rl_1,true_slip_rr_1");
  int rows = 0, noisy = 0;
  while (std::getline(in, row)) {
    std::vector<double> v;
    std::stringstream cells(row);
    for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
    ASSERT_EQ(v.size(), 55u) << row;
    // the estimate's stamp: the 10 ms sensor latency less the 5 ms it does not show, within a tick
    if (v[0] > 0.1) {
      EXPECT_NEAR(v[0] - v[1], 0.0055, 0.0005 + 1e-9) << row;
    }
    noisy += v[3] != v[34];  // x_m against true_x_m
    ++rows;
  }
  EXPECT_GT(rows, 1000);
  EXPECT_GT(noisy, rows / 2) << "the estimate is not the truth";
}

TEST(Cli, IdentifyWritesVehicleAndReport) {
  EXPECT_EQ(run("identify --help").status, 0);
  EXPECT_EQ(run("identify" + outOption()).status, 2) << "--vehicle is required";
  EXPECT_EQ(run("identify --noise loud" + outOption()).status, 2);
  const std::string dir = scratch().path("cli_identify");
  const std::string vehicle = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";
  const Result r = run("identify --vehicle " + vehicle + " --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const codrive::model::VehicleParams p = codrive::model::loadVehicleParams(dir + "/vehicle.yaml");
  EXPECT_NO_THROW(codrive::sim::loadCarParams(dir + "/vehicle.yaml"));
  std::ifstream in(dir + "/identify.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* name : {"tyre.front.pacejka_b_1", "tyre.front.pacejka_c_1", "tyre.front.pacejka_d_1",
                           "tyre.rear.pacejka_b_1", "tyre.rear.pacejka_c_1", "tyre.rear.pacejka_d_1",
                           "aero.lift_coeff_ns2pm2", "aero.drag_coeff_ns2pm2", "aero.rolling_resistance_n"}) {
    ASSERT_TRUE(j["parameters"].contains(name)) << name;
    const double v = j["parameters"][name]["value"];
    EXPECT_LE(j["parameters"][name]["ci95"][0].get<double>(), v);
    EXPECT_GE(j["parameters"][name]["ci95"][1].get<double>(), v);
    EXPECT_FALSE(j["parameters"][name]["at_bound"].get<bool>()) << name;
  }
  EXPECT_NEAR(p.tyre_front.d_1, j["parameters"]["tyre.front.pacejka_d_1"]["value"].get<double>(), 1e-5);
  EXPECT_TRUE(j["fit"].contains("coast_down"));
  EXPECT_EQ(j["maneuvers"]["noise"], "on");
  EXPECT_TRUE(j["validation"]["available"].get<bool>());
  EXPECT_TRUE(j["validation"]["accepted"].get<bool>());
  // the bundled file is what identify finds on its plant: the same model, the same prediction
  EXPECT_NEAR(j["validation"]["identified"]["score"].get<double>(), j["validation"]["nominal"]["score"].get<double>(),
              1e-3 * j["validation"]["nominal"]["score"].get<double>());
  // the logs hold what the car recorded, the truth apart
  const std::string header = readText(dir + "/logs/slalom_15mps.csv").substr(0, 200);
  EXPECT_EQ(header.rfind("t_s,t_est_s,vx_mps", 0), 0u) << header;
  EXPECT_NE(header.find("true_vx_mps"), std::string::npos) << header;
}

/// Fitted on a wet car's logs and validated on the dry car's slalom, the identified model
/// predicts worse than the dry model it started from: refused, with both errors named.
TEST(Cli, IdentifyRefusesAFitThatValidatesWorse) {
  const std::string vehicle = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";
  std::string wet = readText(vehicle);
  for (std::size_t at; (at = wet.find("d_1: 1.6\n")) != std::string::npos;) wet.replace(at, 9, "d_1: 1.1\n");
  const std::string wet_dir = scratch().path("cli_identify_wet"), dry_dir = scratch().path("cli_identify_dry");
  run("identify --vehicle " + temp("wet.yaml", wet) + " --out " + wet_dir);
  ASSERT_EQ(run("identify --vehicle " + vehicle + " --out " + dry_dir).status, 0);
  std::string logs;
  for (const char* name : {"ramp_steer_10mps", "ramp_steer_14mps", "ramp_steer_18mps", "ramp_steer_22mps",
                           "yaw_moment_ramp_steer_14mps", "sine_steer_14mps", "coast_down"})
    logs += " --log " + wet_dir + "/logs/" + name + ".csv";
  const std::string out = scratch().path("cli_identify_refused");
  const Result r = run("identify --vehicle " + vehicle + logs + " --log " + dry_dir + "/logs/slalom_15mps.csv --out " + out);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("refused"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("r RMS"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("v_y RMS"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/identify.json")) << "written for inspection";
  EXPECT_TRUE(std::filesystem::exists(out + "/vehicle.yaml"));
}

TEST(Cli, IdentifyFromLogsAndBadLogs) {
  const std::string vehicle = " --vehicle " + std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";
  // codrive maneuver's log: a coast-down never steers, so it cannot identify the tyres
  const std::string coast = scratch().path("cli_identify_coast");
  ASSERT_EQ(run("maneuver --type coastdown --out " + coast).status, 0);
  int rows = 0;
  {
    std::ifstream in(coast + "/log.csv");
    std::string header;
    std::getline(in, header);
    // as a car records it: the estimate and the commands sent, the truth apart
    EXPECT_EQ(header,
              "t_s,t_est_s,x_m,y_m,psi_rad,vx_mps,vy_mps,r_radps,ax_mps2,ay_mps2,delta_rad,delta_cmd_rad,"
              "torque_fl_nm,torque_fr_nm,torque_rl_nm,torque_rr_nm,slip_fl_1,slip_fr_1,slip_rl_1,slip_rr_1,"
              "true_x_m,true_y_m,true_psi_rad,true_vx_mps,true_vy_mps,true_r_radps,true_ax_mps2,true_ay_mps2,"
              "true_delta_rad,true_torque_fl_nm,true_torque_fr_nm,true_torque_rl_nm,true_torque_rr_nm,"
              "true_slip_fl_1,true_slip_fr_1,true_slip_rl_1,true_slip_rr_1");
    rows = 1;
    int noisy = 0;
    for (std::string line; std::getline(in, line);) {
      ++rows;
      std::vector<double> v;
      std::stringstream cells(line);
      for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
      ASSERT_EQ(v.size(), 37u) << line;
      if (v[0] > 0.1) {
        EXPECT_NEAR(v[0] - v[1], 0.0055, 0.0005 + 1e-9) << line;
      }
      EXPECT_NEAR(v[5], v[23], 0.5) << line;  // vx_mps near true_vx_mps
      noisy += v[5] != v[23];
    }
    EXPECT_GT(noisy, rows / 2) << "the vehicle file's sensors, noise on";
  }
  expectBadInput("identify" + vehicle + " --log " + coast + "/log.csv" + outOption(), coast + "/log.csv", rows);
  // a good log: a slalom while slowing down, in the fm_n convention; a single log has no validation
  std::string good = "t_s,vx_mps,vy_mps,r_radps,ax_mps2,ay_mps2,delta_rad,fm_n\n";
  for (int k = 0; k < 400; ++k) {
    const double t = 0.005 * k;
    good += std::to_string(t) + "," + std::to_string(20.0 - 2.0 * t) + ",0," + std::to_string(0.3 * std::sin(t)) +
            ",-1," + std::to_string(3.0 * std::sin(t)) + "," + std::to_string(0.03 * std::sin(t)) + ",0\n";
  }
  const std::string dir = scratch().path("cli_identify_log");
  const Result ok = run("identify" + vehicle + " --log " + temp("good.csv", good) + " --out " + dir);
  EXPECT_NE(ok.status, 2) << ok.err;
  if (std::filesystem::exists(dir + "/identify.json")) {
    std::ifstream in(dir + "/identify.json");
    EXPECT_FALSE(nlohmann::json::parse(in)["validation"]["available"].get<bool>());
  }
  std::string nan_log = good;
  nan_log.replace(nan_log.find("\n0.005") + 1, 5, "nan");
  expectBadInput("identify" + vehicle + " --log " + temp("nan.csv", nan_log) + outOption(), "nan.csv", 3);
  std::string word_log = good;
  word_log.replace(word_log.find(",-1,"), 4, ",x,");
  expectBadInput("identify" + vehicle + " --log " + temp("word.csv", word_log) + outOption(), "word.csv", 2);
  expectBadInput("identify" + vehicle + " --log " + temp("short.csv", good.substr(0, 2000)) + outOption(), "short.csv");
  std::string no_delta = good;
  no_delta.replace(no_delta.find("delta_rad"), 9, "steer_rad");
  expectBadInput("identify" + vehicle + " --log " + temp("column.csv", no_delta) + outOption(), "column.csv", 1);
}


// --- the command line a team expects: names of bundled tracks, real cone files, help, version ---

TEST(Cli, VersionNamesTheProjectVersion) {
  const Result r = run("--version");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("codrive 0.1.0", 0), 0u) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

/// The long options a command's --help lists.
std::vector<std::string> helpOptions(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find("--");
    if (at == std::string::npos || line.find_first_not_of(' ') != at) continue;
    const std::size_t end = line.find_first_of(" =,", at);
    names.push_back(line.substr(at, end == std::string::npos ? std::string::npos : end - at));
  }
  return names;
}

/// The --help entry of one option: its line and the description lines under it.
std::string helpLine(const std::string& help, const std::string& option) {
  std::istringstream in(help);
  std::string entry;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    const std::size_t first = line.find_first_not_of(' ');
    const bool starts_option = first != std::string::npos && line[first] == '-';
    if (starts_option) {
      if (inside) break;
      const std::size_t end = line.find_first_of(" =,", first);
      inside = line.substr(first, end - first) == option;
    } else if (inside && first == std::string::npos) {
      break;
    }
    if (inside) entry += line + "\n";
  }
  return entry;
}

TEST(Cli, EveryOptionShowsItsDefaultAndIsInTheReadme) {
  const std::string readme = readText(std::string(CODRIVE_DATA_DIR) + "/README.md");
  ASSERT_FALSE(readme.empty());
  // the README's usage: a code-block line `codrive COMMAND ...` for each command
  const std::vector<std::string> code = codrive::test::splitMarkdown(readme).code;
  const auto usage = [&](const std::string& command) {
    const std::regex line(" *codrive " + command + "( .*)?");
    return std::any_of(code.begin(), code.end(), [&](const std::string& l) { return std::regex_match(l, line); });
  };
  for (const std::string command : {"optimize", "simulate", "maneuver", "compare", "report", "identify", "study",
                                    "study merge", "tracks"}) {
    const Result r = run(command + " --help");
    ASSERT_EQ(r.status, 0) << command << "\n" << r.err;
    ASSERT_FALSE(r.out.empty()) << command;
    EXPECT_TRUE(usage(command)) << "codrive " << command << " has no usage line in the README's code blocks";
    for (const std::string& option : helpOptions(r.out)) {
      if (option == "--help") continue;
      // the README's option table lists each option in backticks
      EXPECT_NE(readme.find("`" + option), std::string::npos) << command << " " << option << " is not in the README";
      const std::string line = helpLine(r.out, option);
      // a default (CLI11's "=value" or "(default: ...)") or REQUIRED
      const bool says = line.find("=") != std::string::npos || line.find("(default: ") != std::string::npos ||
                        line.find("REQUIRED") != std::string::npos || line.find("required") != std::string::npos;
      EXPECT_TRUE(says) << command << " " << option << ": no default in --help: " << line;
    }
  }
  // the defaults with their units, as the code has them
  const Result optimize = run("optimize --help");
  // --track --vehicle --vmax --track-margin --ds --tro-config --solver --out
  EXPECT_EQ(helpOptions(optimize.out).size(), 8u) << optimize.out;
  EXPECT_NE(helpLine(optimize.out, "--solver").find("solver.name, codrive as shipped"), std::string::npos)
      << optimize.out;
  EXPECT_NE(helpLine(optimize.out, "--tro-config").find("(default: config/tro.yaml)"), std::string::npos)
      << optimize.out;
  EXPECT_NE(helpLine(optimize.out, "--ds").find("[m]"), std::string::npos) << optimize.out;
  EXPECT_NE(helpLine(optimize.out, "--ds").find("=0.5"), std::string::npos) << optimize.out;
  EXPECT_NE(helpLine(optimize.out, "--track-margin").find("=0.6"), std::string::npos) << optimize.out;
  EXPECT_NE(helpLine(optimize.out, "--vmax").find("[m/s] (default: none)"), std::string::npos) << optimize.out;
  const Result simulate = run("simulate --help");
  EXPECT_NE(helpLine(simulate.out, "--laps").find("=5"), std::string::npos) << simulate.out;
  EXPECT_NE(helpLine(simulate.out, "--ds").find("=0.5"), std::string::npos) << simulate.out;
  const Result compare = run("compare --help");
  EXPECT_NE(helpLine(compare.out, "--ds").find("=0.5"), std::string::npos) << compare.out;
  const Result maneuver = run("maneuver --help");
  EXPECT_NE(helpLine(maneuver.out, "--traction-control").find("=on"), std::string::npos) << maneuver.out;
  // --ds is checked like optimize's
  EXPECT_EQ(run("simulate --ds 0" + outOption()).status, 2);
  EXPECT_EQ(run("compare --ds -1" + outOption()).status, 2);
}

TEST(Cli, TracksListsEveryBundledTrackWithKindLengthAndSource) {
  const Result r = run("tracks");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& e : std::filesystem::directory_iterator(std::string(CODRIVE_DATA_DIR) + "/data/tracks")) {
    const std::string ext = e.path().extension().string();
    if (ext != ".csv" && ext != ".yaml") continue;
    const std::string stem = e.path().stem().string();
    EXPECT_NE(r.out.find("\n" + stem), std::string::npos) << stem << " missing:\n" << r.out;
  }
  auto row = [&](const std::string& name) {
    const std::size_t at = r.out.find("\n" + name + " ");
    return at == std::string::npos ? std::string() : r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
  };
  const std::string fsg = row("fsg2019_cones");
  EXPECT_NE(fsg.find("cones"), std::string::npos) << fsg;
  EXPECT_NE(fsg.find("PacSim/pacsim: tracks/FSG19.yaml"), std::string::npos) << fsg;
  EXPECT_NE(fsg.find("MIT"), std::string::npos) << fsg;
  const std::string monza = row("monza_centerline");
  EXPECT_NE(monza.find("centre line"), std::string::npos) << monza;
  EXPECT_NE(monza.find("LGPL-3.0"), std::string::npos) << monza;
  EXPECT_NE(monza.find(" m "), std::string::npos) << monza;
  const std::string circle = row("circle_r15");
  EXPECT_NE(circle.find("94.2 m"), std::string::npos) << circle;  // 2 pi 15 m
  EXPECT_FALSE(row("fsg2019_cones.csv").empty()) << "the CSV that shares the YAML's name: " << r.out;
  EXPECT_TRUE(row("fsg2019_cones.yaml").empty()) << "the YAML has the bare name: " << r.out;
}

TEST(Cli, TrackByBundledNameAndUnknownNames) {
  const std::string dir = scratch().path("cli_by_name");
  const Result r = run("optimize --track fse2023_cones --ds 1.0 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  // the simulator's own file, its timing gate said once
  const nlohmann::json tro = readJson(dir + "/tro.json");
  EXPECT_NE(tro["settings"]["track"]["file"].get<std::string>().find("data/tracks/fse2023_cones.yaml"), std::string::npos);
  const std::string note = "codrive: note: ";
  ASSERT_NE(r.err.find(note), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(note), r.err.rfind(note)) << "said once:\n" << r.err;
  EXPECT_NE(r.err.find("skipped 2 timekeeping"), std::string::npos) << r.err;
  // an unknown name: one line naming it and the names there are
  const Result bad = run("optimize --track fsg2099" + outOption());
  expectBadInput("optimize --track fsg2099" + outOption(), "fsg2099");
  EXPECT_NE(bad.err.find("fsg2019_cones"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("codrive tracks"), std::string::npos) << bad.err;
  // the same for every command that takes --track
  expectBadInput("simulate --track fsg2099" + outOption(), "fsg2099");
  expectBadInput("compare --track fsg2099" + outOption(), "fsg2099");
  expectBadInput("study --track fsg2099 --runs 1 --laps 1" + outOption(), "fsg2099");
}

/// A PacSim ring as PacSim writes a competition track: start cones (big-orange) inside the right
/// list, small orange cones in both lists, the timing gate, cones off the lanes in unknown:.
std::string pacsimRing(const std::string& left_class = "blue") {
  std::ostringstream o;
  o << "track:\n  version: 1.0\n  lanesFirstWithLastConnected: true\n  start:\n    position: [0.0, 0.0, 0.0]\n"
    << "    orientation: [0.0, 0.0, 0.0]\n  left:\n";
  auto cone = [&](double r, int i, const std::string& cls) {
    const double a = 2.0 * M_PI * i / 40;
    o << "  - position: [" << r * std::cos(a) << ", " << r * std::sin(a) << ", 0.0]\n    class: " << cls << "\n";
  };
  for (int i = 0; i < 40; ++i) cone(18.0, i, i == 20 ? "small-orange" : left_class);
  o << "  right:\n";
  for (int i = 0; i < 40; ++i) cone(22.0, i, i < 2 ? "big-orange" : (i == 20 ? "small-orange" : "yellow"));
  o << "  time_keeping:\n  - position: [0.0, 17.0, 0.0]\n    class: timekeeping\n"
    << "  - position: [0.0, 23.0, 0.0]\n    class: timekeeping\n"
    << "  unknown:\n  - position: [40.0, 40.0, 0.0]\n    class: unknown\n";
  return o.str();
}

TEST(Cli, RealPacsimFilesAreReadAsTheyAre) {
  const std::string dir = scratch().path("cli_pacsim");
  const Result r = run("optimize --track " + temp("ring.yaml", pacsimRing()) + " --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("codrive: note: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("skipped 2 timekeeping, 1 unknown (they mark no boundary)"), std::string::npos) << r.err;
  EXPECT_NEAR(readJson(dir + "/tro.json")["track_length_m"].get<double>(), 2.0 * M_PI * 20.0, 1.0);
  // bad input names file and line, exit 2
  std::string purple = pacsimRing();
  purple.replace(purple.find("class: blue"), 11, "class: purple");
  expectBadInput("optimize --track " + temp("purple.yaml", purple) + outOption(), "purple.yaml", 9);
  std::string open = pacsimRing();
  open.replace(open.find("true"), 4, "false");
  expectBadInput("optimize --track " + temp("open.yaml", open) + outOption(), "open.yaml", 3);
  expectBadInput("optimize --track " + temp("green.csv", "tag,x,y\nblue,1,2\ngreen,3,4\n") + outOption(), "green.csv", 3);
}

}  // namespace
