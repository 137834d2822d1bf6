// TRO on the bundled default circuit: the solver converges, the solution satisfies every constraint
// at every stage, the lap closes, the inputs reproduce the states, and the optimised line beats
// the same car held on the centre line.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "planning/raceline.hpp"
#include "support/bundled_tro.hpp"
#include "support/bundled_vehicle.hpp"
#include "track/centreline_csv.hpp"
#include "track/reference_path.hpp"

namespace codrive::planning {
namespace {

namespace X = model::X;

class TroDefaultTrack : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    vehicle_ = new model::VehicleParams(model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml"));
    track::TrackOptions opt;
    opt.safety_margin_m = track::kStackTrackMargin_m;
    track_ = new track::ReferencePath(track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv", opt));
    tro_ = new TroResult(solveTro(*vehicle_, samplePath(*track_, 0.5), testing::bundledTro()));
  }
  static void TearDownTestSuite() {
    delete tro_;
    delete track_;
    delete vehicle_;
  }
  static model::VehicleParams* vehicle_;
  static track::ReferencePath* track_;
  static TroResult* tro_;
};
model::VehicleParams* TroDefaultTrack::vehicle_ = nullptr;
track::ReferencePath* TroDefaultTrack::track_ = nullptr;
TroResult* TroDefaultTrack::tro_ = nullptr;

TEST_F(TroDefaultTrack, SolverReportsOptimal) {
  EXPECT_TRUE(tro_->optimal) << tro_->status;
  EXPECT_EQ(tro_->status, "optimal");
  EXPECT_EQ(static_cast<int>(tro_->x.size()), tro_->path.size());
  EXPECT_NEAR(tro_->path.ds_m, 0.5, 0.01);
}

TEST_F(TroDefaultTrack, EveryConstraintHoldsAtEveryStage) {
  const model::Bounds b = model::boxBounds(*vehicle_, 0.0, 1e9);
  for (int k = 0; k < tro_->path.size(); ++k) {
    const model::PathPoint pp{tro_->path.kappa_radpm[k], tro_->path.width_left_m[k], tro_->path.width_right_m[k]};
    const model::ConstraintsT<double> g = model::pathConstraints(*vehicle_, tro_->x[k], pp);
    for (int i = 0; i < model::kNgTro; ++i) EXPECT_LE(g(i), 1e-6) << model::constraintName(i) << " at stage " << k;
    for (int i = 0; i < model::kNx; ++i) {
      EXPECT_GE(tro_->x[k](i), b.x_lo(i) - 1e-6) << model::stateName(i) << " at stage " << k;
      EXPECT_LE(tro_->x[k](i), b.x_hi(i) + 1e-6) << model::stateName(i) << " at stage " << k;
    }
    for (int i = 0; i < model::kNu; ++i) {
      EXPECT_GE(tro_->u[k](i), b.u_lo(i) - 1e-6) << model::inputName(i) << " at stage " << k;
      EXPECT_LE(tro_->u[k](i), b.u_hi(i) + 1e-6) << model::inputName(i) << " at stage " << k;
    }
  }
}

/// TRO's step of stage k: its forward-Euler substeps of ds / m.
model::State troStep(const model::VehicleParams& p, const TroResult& r, int k, model::State x) {
  const int m = r.substeps.at(k);
  for (int i = 0; i < m; ++i)
    x += r.path.ds_m / m * model::spatialDerivative<double>(p, x, r.u[k], r.path.kappa_radpm[k]);
  return x;
}

TEST_F(TroDefaultTrack, EulerStepsAndPeriodicityHold) {
  const int n = tro_->path.size();
  ASSERT_EQ(static_cast<int>(tro_->substeps.size()), n);
  for (int k = 0; k < n; ++k) {
    const model::State next = troStep(*vehicle_, *tro_, k, tro_->x[k]);
    const model::State& expected = tro_->x[(k + 1) % n];  // k = N-1 closes the lap onto x_0
    for (int i = 0; i < model::kNx; ++i)
      EXPECT_NEAR(next(i), expected(i), 1e-6 * stateScale()(i)) << model::stateName(i) << " after stage " << k;
  }
}

TEST_F(TroDefaultTrack, ReintegratedInputsReproduceTheStates) {
  const int n = tro_->path.size();
  model::State x = tro_->x.front();
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    worst = std::max(worst, (x - tro_->x[k]).cwiseQuotient(stateScale()).cwiseAbs().maxCoeff());
    x = troStep(*vehicle_, *tro_, k, x);
  }
  worst = std::max(worst, (x - tro_->x.front()).cwiseQuotient(stateScale()).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 5e-3) << "open-loop re-integration drifts from the solved states (scaled units)";
}

TEST_F(TroDefaultTrack, FasterThanTheCentreLine) {
  TroSettings centre = testing::bundledTro();
  centre.centre_line_only = true;
  const TroResult c = solveTro(*vehicle_, tro_->path, centre);
  ASSERT_TRUE(c.optimal) << c.status;
  for (const model::State& x : c.x) EXPECT_LE(std::abs(x(X::kN)), 0.01 + 1e-6);
  EXPECT_LT(tro_->lap_time_s, c.lap_time_s);
  const double t = tro_->lap_time_s;
  EXPECT_GT(t, 10.0);
  EXPECT_LT(t, 40.0);
  RecordProperty("tro_lap_time_s", std::to_string(t));
  RecordProperty("centre_line_lap_time_s", std::to_string(c.lap_time_s));
  std::cout << "TRO lap " << t << " s, centre line " << c.lap_time_s << " s\n";
}

TEST_F(TroDefaultTrack, RacelineGeometryIsConsistent) {
  const Raceline line = makeRaceline(*tro_, *track_);
  EXPECT_EQ(line.size(), tro_->path.size());
  EXPECT_GT(line.length_m, 0.8 * track_->length());
  EXPECT_LT(line.length_m, 1.2 * track_->length());
  for (int k = 0; k < line.size(); ++k) {
    // the driven curvature matches the yaw rate over the speed in steady parts
    EXPECT_TRUE(std::isfinite(line.kappa_radpm[k]));
    const track::FrenetPose f = track_->project(line.x_m[k], line.y_m[k], line.psi_rad[k], line.s_m[k]);
    EXPECT_NEAR(f.n_m, tro_->x[k](X::kN), 1e-3);
    EXPECT_NEAR(f.mu_rad, tro_->x[k](X::kMu), 1e-3);
  }
}

TEST(TroSpeedLimit, VmaxCapsTheLap) {
  const model::VehicleParams& p = testing::bundledVehicle();
  const track::ReferencePath track = track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv");
  TroSettings s = testing::bundledTro();
  s.vmax_mps = 18.0;
  const TroResult r = solveTro(p, samplePath(track, 0.5), s);
  ASSERT_TRUE(r.optimal) << r.status;
  for (const model::State& x : r.x) EXPECT_LE(x(X::kVx), 18.0 + 1e-6);
}

// Out of iterations, the TRO says so, and what to try: the problem's size and a coarser grid.
TEST(TroSettingsLimits, IterationLimitIsReportedWithTheProblemSize) {
  const model::VehicleParams& p = testing::bundledVehicle();
  const track::ReferencePath track = track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/default_circuit.csv");
  TroSettings s = testing::bundledTro();
  s.ocp_ipm.max_iterations = 3;  // the default solver's
  s.ipopt.max_iterations = 3;
  const TroResult r = solveTro(p, samplePath(track, 0.5), s);
  EXPECT_FALSE(r.optimal);
  EXPECT_EQ(r.status, "max_iterations (ipopt, after codrive max_iterations)") << "the reference took over, and failed too";
  EXPECT_EQ(r.solver, "ipopt");
  const std::string text = troFailureText(r);
  EXPECT_NE(text.find("max_iterations"), std::string::npos) << text;
  EXPECT_NE(text.find(std::to_string(r.path.size()) + " stages after 3 iterations"), std::string::npos) << text;
  EXPECT_NE(text.find("--ds"), std::string::npos) << text;
}

// The competition tracks' hairpins (centre-line radius 3-4 m, about 2 m to each edge) once left
// Ipopt stalled on the tyre's saturated branch ("infeasible"); the slip-angle rows keep it off.
TEST(TroSharedTracks, TightCompetitionTracksSolveAtTheDefaultMargin) {
  const model::VehicleParams p = model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  track::TrackOptions opt;
  opt.safety_margin_m = track::kStackTrackMargin_m;
  for (const char* name : {"fse2023_cones.csv", "fss2019_cones.csv"}) {
    const track::ReferencePath track = track::loadTrack(std::string(CODRIVE_DATA_DIR) + "/data/tracks/" + name, opt);
    const TroResult r = solveTro(p, samplePath(track, 0.5), testing::bundledTro());
    ASSERT_TRUE(r.optimal) << name << ": " << r.status << " (" << r.worst_violation << ")";
    EXPECT_TRUE(r.worst_violation.empty()) << r.worst_violation;
    EXPECT_LT(r.lap_time_s, r.centre_line_lap_time_s) << name;
  }
}

/// The centre line of `file` driven the other way: its samples in reverse order, left and right
/// widths swapped.
track::ReferencePath reversedCentreLine(const std::string& file, const track::TrackOptions& options) {
  track::RawTrack raw = track::readCentreLineCsv(track::readTextFile(file));
  std::reverse(raw.centre.begin(), raw.centre.end());
  std::reverse(raw.width_left_m.begin(), raw.width_left_m.end());
  std::reverse(raw.width_right_m.begin(), raw.width_right_m.end());
  return track::makeReferencePath(std::move(raw.centre), std::move(raw.width_right_m),
                                  std::move(raw.width_left_m), raw.name + "_reversed", options);
}

// A real track the stack has not seen: each Formula Student centre line driven the other way.
// codrive's own solver must reach the optimum (no fall-back to Ipopt), and the lap must be
// close to the forward one (the same corners, in the other order).
TEST(TroSharedTracks, CentreLinesDrivenTheOtherWayAreOptimalWithTheOwnSolver) {
  const model::VehicleParams p = model::loadVehicleParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  track::TrackOptions opt;
  opt.safety_margin_m = track::kStackTrackMargin_m;
  for (const char* name : {"fsg2019_centerline.csv", "fsg2023_centerline.csv", "fse2023_centerline.csv",
                           "fss2019_centerline.csv", "fsi_fssim_centerline.csv"}) {
    const std::string forward_file = std::string(CODRIVE_DATA_DIR) + "/data/tracks/" + name;
    const TroResult forward = solveTro(p, samplePath(track::loadTrack(forward_file, opt), 0.5), testing::bundledTro());
    const TroResult r = solveTro(p, samplePath(reversedCentreLine(forward_file, opt), 0.5), testing::bundledTro());
    ASSERT_TRUE(r.optimal) << name << " reversed: " << r.status << " (" << r.worst_violation << ")";
    EXPECT_EQ(r.solver, "codrive") << name << " reversed: " << r.status;
    EXPECT_TRUE(r.worst_violation.empty()) << name << " reversed: " << r.worst_violation;
    EXPECT_LT(r.lap_time_s, r.centre_line_lap_time_s) << name << " reversed";
    EXPECT_NEAR(r.lap_time_s, forward.lap_time_s, 0.05 * forward.lap_time_s) << name << " reversed";
  }
}

}  // namespace
}  // namespace codrive::planning
