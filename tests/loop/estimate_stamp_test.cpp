// The latency the estimate's stamp does not show (sim.delays.sensors_unstamped_s): the estimator
// stamps each estimate with the true sample time plus it, and both stacks take their latency
// from the stamp alone. The full stack's LLC reads the estimate's age for its delay shift; the
// baseline predicts from the stamp to when its plan acts. Neither reads the vehicle file's sim:
// section: the same plant with another file's delays drives bit for bit the same.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "support/bundled_race.hpp"
#include "loop/link.hpp"
#include "loop/closed_loop.hpp"
#include "loop/components/mpc_component.hpp"
#include "support/bundled_llc.hpp"
#include "support/temp_dir.hpp"

namespace codrive::sim {
namespace {

const std::string kVehicleFile = std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml";
const std::string kLlcFile = std::string(CODRIVE_DATA_DIR) + "/config/llc.yaml";

RaceSetup race(const std::string& stack) {
  const RaceInputs in = testing::bundledRaceInputs(stack);
  return testing::preparedWithoutDeadline(in);  // runs compare bit for bit
}

const RaceSetup& preparedRace(const std::string& stack) {
  static const RaceSetup full = race("full");
  static const RaceSetup baseline = race("baseline");
  return stack == "full" ? full : baseline;
}

RunSummary drive(const std::string& stack, const CarParams& plant, const std::string& vehicle_file, double t_s,
                 bool noise = false) {
  LoopOptions opt;
  opt.laps = 1;
  opt.noise = noise;
  opt.max_time_s = t_s;
  return runOnCar(preparedRace(stack), testing::carInputsWith(plant), opt);
}

CarParams carWithUnstamped(double unstamped_s) {
  CarParams car = loadCarParams(kVehicleFile);
  car.delays.sensors_unstamped_s = unstamped_s;
  return car;
}

TEST(EstimateStamp, TheFullStacksLlcSeesOnlyTheLatencyTheStampShows) {
  ASSERT_TRUE(loadStack(std::string(CODRIVE_DATA_DIR) + "/config/stacks.yaml", "full").aids.adaptive_delay_shift);
  const control::LlcGains& llc = codrive::testing::bundledLlcConfig().full;
  for (const double unstamped_s : {0.0, 0.005, 0.01}) {
    const CarParams car = carWithUnstamped(unstamped_s);
    const double visible_s = car.delays.sensors_s - unstamped_s;
    const RunSummary s = drive("full", car, kVehicleFile, 1.5);
    ASSERT_GT(s.log.size(), 250u);
    EXPECT_DOUBLE_EQ(s.delays.sensors_unstamped_s, unstamped_s);
    int rows = 0;
    for (const LogRow& r : s.log) {
      if (r.t_s < car.delays.sensors_s + 2e-3) continue;  // the first sample's arrival
      // the row's estimate is the newest one (estimated one base tick before the row): its stamp
      // lags the computer's clock by the visible latency
      EXPECT_NEAR(r.t_s - r.t_est_s, visible_s + 1e-3, 1e-9) << "t " << r.t_s << ", unstamped " << unstamped_s;
      ++rows;
    }
    EXPECT_GT(rows, 250);
    // until the steering has moved enough for the steering lag estimator (the launch's first
    // tenth of a second), the lag is the reference one and the shift moves with the estimate's
    // age by its stamp alone
    int reference_rows = 0;
    for (const LogRow& r : s.log) {
      if (r.t_s < car.delays.sensors_s + 2e-3) continue;  // the first sample's arrival
      if (std::abs(r.delay_shift_s - (llc.sampler.delay_shift_s + visible_s - llc.estimate_age_reference_s)) > 1e-9)
        break;
      ++reference_rows;
    }
    EXPECT_GE(reference_rows, 20) << "unstamped " << unstamped_s;
  }
}

TEST(EstimateStamp, TheBaselinePredictsFromTheEstimatesStamp) {
  const RaceSetup& r = preparedRace("baseline");
  planning::MpcSettings settings = r.mpc;
  settings.torque_vectoring = false;
  ASSERT_DOUBLE_EQ(settings.computation_delay_s, 0.005) << "the stack's own figure (mpc.yaml)";
  // the car on its line at speed, the same state stamped at two ages; near the start, where
  // the MPC's projection is warm-started
  int i = 0;
  while (r.line.s_m[i] < 15.0) ++i;
  const double s_line = r.line.s_m[i];
  const Eigen::Vector2d at = r.track->toCartesian(s_line, r.line.x[i](model::X::kN));
  VehicleState x;
  x.x_m = at.x();
  x.y_m = at.y();
  x.psi_rad = r.track->heading(s_line) + r.line.x[i](model::X::kMu);
  x.vx_mps = r.line.x[i](model::X::kVx);
  x.vy_mps = r.line.x[i](model::X::kVy);
  x.r_radps = r.line.x[i](model::X::kR);
  x.delta_rad = r.line.x[i](model::X::kDelta);
  ASSERT_GT(x.vx_mps, 8.0);
  const double t_s = 1.0;
  auto advance_m = [&](double age_s) {
    Link<VehicleState> estimate(0.0, 2);
    Link<PlanMessage> plan(0.0, 2);
    MpcComponent mpc(r.vehicle, settings, r.line, r.track, estimate, plan,
                     LatencyPrediction{true, settings.computation_delay_s});
    VehicleState e = x;
    e.t_s = t_s - age_s;
    estimate.send(t_s, e);
    mpc.step(t_s);
    const PlanMessage& m = *plan.lastSent();
    // the plan starts when it acts, from the state predicted from the stamp to then
    EXPECT_NEAR(m.targets.t_s.front(), t_s + settings.computation_delay_s, 1e-12);
    return m.plan_s_m.front() - m.s_m;
  };
  const double from_old = advance_m(0.010);  // 10 ms + 5 ms of prediction
  const double from_new = advance_m(0.0);    // 5 ms
  EXPECT_NEAR(from_old, x.vx_mps * 0.015, 0.02 * x.vx_mps * 0.015);
  EXPECT_NEAR(from_new, x.vx_mps * 0.005, 0.02 * x.vx_mps * 0.005);
}

/// The bundled vehicle file with every latency of its sim: section changed.
std::string vehicleFileWithOtherDelays(const std::string& dir) {
  std::ifstream in(kVehicleFile);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"sensors_s: 0.01 ", "sensors_s: 0.04 "},
                                 {"sensors_unstamped_s: 0.005", "sensors_unstamped_s: 0.02"},
                                 {"steering_s: 0.02 ", "steering_s: 0.05 "},
                                 {"torque_bus_s: 0.003", "torque_bus_s: 0.01"},
                                 {"mpc_computation_s: 0.005", "mpc_computation_s: 0.02"}}) {
    const std::size_t at = s.find(from, s.find("\nsim:"));
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
  }
  const std::string path = dir + "/vehicle.yaml";
  std::ofstream(path) << s;
  EXPECT_DOUBLE_EQ(loadCarParams(path).delays.sensors_s, 0.04);
  return path;
}

TEST(EstimateStamp, NeitherStackReadsTheVehicleFilesSimSection) {
  const codrive::test::TempDir dir;
  const std::string other = vehicleFileWithOtherDelays(dir.path());
  const CarParams car = loadCarParams(kVehicleFile);
  for (const std::string stack : {"full", "baseline"}) {
    // the same plant; the file the stack is given says other latencies
    const RunSummary a = drive(stack, car, kVehicleFile, 4.0, true);
    const RunSummary b = drive(stack, car, other, 4.0, true);
    ASSERT_EQ(a.log.size(), b.log.size()) << stack;
    ASSERT_GT(a.log.size(), 700u);
    int differ = 0;
    for (std::size_t k = 0; k < a.log.size(); ++k) {
      const LogRow& p = a.log[k];
      const LogRow& q = b.log[k];
      differ += p.delta_cmd_rad != q.delta_cmd_rad || p.torque_fl_nm != q.torque_fl_nm ||
                p.torque_rr_nm != q.torque_rr_nm || p.truth.x_m != q.truth.x_m || p.truth.y_m != q.truth.y_m;
    }
    EXPECT_EQ(differ, 0) << stack << ": the stack read the vehicle file's sim: section";
    EXPECT_GT(a.log.back().truth.vx_mps, 8.0) << stack << ": the car is racing";
  }
}

}  // namespace
}  // namespace codrive::sim
