// MPC-Curv: the closed loop on its own planning model, the real-time SQP against Ipopt on the
// same problem, and robustness against bad warm starts and bad initial states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/error.hpp"

#include "planning/emergency_settings.hpp"
#include "planning/mpc_curv.hpp"
#include "loop/closed_loop.hpp"
#include "solver/nlp/ipopt_ocp_solver.hpp"
#include "support/bundled_race.hpp"
#include "support/temp_dir.hpp"

namespace codrive::planning {
namespace {

namespace X = model::X;

class MpcDefaultTrack : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    race_ = new sim::RaceSetup(testing::preparedWithoutDeadline(testing::bundledRaceInputs()));
  }
  static void TearDownTestSuite() { delete race_; }

  /// An estimate on the TRO line at sample k, optionally displaced.
  static MpcEstimate onLine(int k, double dn = 0.0, double dmu = 0.0) {
    MpcEstimate e;
    e.s_m = race_->line.s_m[k];
    e.x = race_->line.x[k];
    e.x(X::kN) += dn;
    e.x(X::kMu) += dmu;
    return e;
  }
  static bool finitePlan(const MpcPlan& p) {
    for (const auto& x : p.x)
      if (!x.allFinite()) return false;
    for (const auto& u : p.u)
      if (!u.allFinite()) return false;
    return !p.x.empty();
  }
  static sim::RaceSetup* race_;
};
sim::RaceSetup* MpcDefaultTrack::race_ = nullptr;

TEST_F(MpcDefaultTrack, FiveLapsOnThePlanningModelStayOnTrackNearTheTroLap) {
  sim::LoopOptions opt;
  opt.laps = 5;
  opt.keep_log = false;
  const sim::RunSummary s = sim::runOnModel(*race_, opt);
  ASSERT_TRUE(s.completed) << s.failure;
  ASSERT_EQ(static_cast<int>(s.laps.size()), 5);
  EXPECT_FALSE(s.left_track) << "body beyond the edge by " << s.max_abs_n_excess_m << " m";
  std::string outcomes;
  for (int i = 0; i < solver::kSqpStatusCount; ++i)
    outcomes += std::string(" ") + solver::toString(static_cast<solver::SqpStatus>(i)) + " " +
                std::to_string(s.mpc_outcomes[static_cast<std::size_t>(i)]);
  // Every tick's QP converges (a QP stopped at its iteration limit or deadline is a failed tick:
  // the shifted previous plan drives on).
  EXPECT_EQ(s.mpc_failures, 0) << "MPC outcomes:" << outcomes;
  const double tro = race_->tro.lap_time_s;
  for (const sim::LapRecord& l : s.laps) {
    if (l.lap < 2) continue;
    EXPECT_LE(l.time_s, 1.02 * tro) << "flying lap " << l.lap;
    EXPECT_GE(l.time_s, 0.99 * tro) << "faster than the offline optimum: lap timing is off";
  }
  std::cout << "TRO " << tro << " s; flying laps best " << s.best_lap_s << " s, mean " << s.mean_lap_s
            << " s; MPC median " << s.mpc.median_ms << " ms, max " << s.mpc.max_ms << " ms\n";
}

TEST_F(MpcDefaultTrack, ConvergedSqpEqualsIpopt) {
  MpcSettings settings = race_->mpc;
  settings.sqp.max_iterations = 200;
  settings.sqp.time_limit_s = 60.0;
  settings.sqp.step_tolerance = 1e-8;
  settings.sqp.hessian_floor = 1e-3;
  settings.sqp.qp.tol_stationarity = settings.sqp.qp.tol_equality = settings.sqp.qp.tol_inequality = 1e-10;
  settings.sqp.qp.tol_complementarity = 1e-11;
  settings.sqp.qp.refinement_steps = 3;
  settings.sqp.qp.time_limit_s = 60.0;
  for (int k : {60, 300}) {
    MpcCurv mpc(race_->vehicle, settings, race_->line, race_->track);
    // displaced towards the centre line, so the initial state stays inside the edges (the
    // hard-constrained Ipopt problem must be feasible)
    const double dn = race_->line.x[k](X::kN) > 0.0 ? -0.2 : 0.2;
    const MpcPlan& plan = mpc.step(onLine(k, dn, 0.0));
    ASSERT_TRUE(plan.ok) << statusText(plan);
    ASSERT_EQ(mpc.sqp().stats().status, solver::SqpStatus::Converged) << "step " << mpc.sqp().stats().step_norm;
    // Ipopt on the identical problem (same path data), from the SQP's point
    MpcProblem problem = mpc.problem();
    std::vector<Eigen::VectorXd> z = mpc.warmStart();
    Eigen::VectorXd xt = mpc.warmStartTerminal();
    problem.setInitialGuess(&z, &xt);
    solver::IpoptSettings is;
    is.tolerance = 1e-10;
    is.constraint_tolerance = 1e-10;
    is.threads = 1;
    const solver::IpoptOcpResult ref = solver::solveWithIpopt(problem, is);
    ASSERT_TRUE(ref.optimal) << ref.status;
    double dz = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i) dz = std::max(dz, (ref.z[i] - z[i]).cwiseAbs().maxCoeff());
    dz = std::max(dz, (ref.x_terminal - xt).cwiseAbs().maxCoeff());
    EXPECT_LT(dz, 1e-4) << "SQP and Ipopt optima differ (scaled variables) at sample " << k;
  }
}

TEST_F(MpcDefaultTrack, RecoversFromAZeroWarmStart) {
  MpcCurv mpc(race_->vehicle, race_->mpc, race_->line, race_->track);
  MpcEstimate e = onLine(200);
  mpc.step(e);
  // overwrite the warm start with zeros (a corrupted solution) and keep ticking
  auto& ws = const_cast<std::vector<Eigen::VectorXd>&>(mpc.warmStart());
  for (auto& z : ws) z.setZero();
  for (int i = 0; i < 10; ++i) {
    e.t_s += 0.025;
    const MpcPlan& p = mpc.step(e);
    EXPECT_TRUE(finitePlan(p)) << "tick " << i;
  }
  EXPECT_TRUE(mpc.plan().ok) << statusText(mpc.plan());
}

TEST_F(MpcDefaultTrack, TheLinearisationThreadsGiveTheSamePlanBitForBit) {
  // The shipped configuration shares the stages between two threads; one thread is the
  // reference. Each stage's QP data must not depend on which thread computed them.
  ASSERT_GE(race_->mpc.sqp.linearization_threads, 2) << "the shipped configuration is single-threaded";
  MpcSettings one = race_->mpc;
  one.sqp.linearization_threads = 1;
  MpcCurv shared(race_->vehicle, race_->mpc, race_->line, race_->track);
  MpcCurv alone(race_->vehicle, one, race_->line, race_->track);
  MpcEstimate e = onLine(40, 0.3, 0.05);
  for (int tick = 0; tick < 40; ++tick, e.t_s += 0.025) {
    const MpcPlan& a = shared.step(e);
    const MpcPlan& b = alone.step(e);
    ASSERT_EQ(a.qp_iterations, b.qp_iterations) << "tick " << tick;
    for (std::size_t k = 0; k < a.u.size(); ++k) ASSERT_EQ(a.u[k], b.u[k]) << "tick " << tick << ", stage " << k;
    for (std::size_t k = 0; k < a.x.size(); ++k) ASSERT_EQ(a.x[k], b.x[k]) << "tick " << tick << ", stage " << k;
    // the next estimate follows the plan, as the car would
    e.s_m = a.s_m[1];
    e.x = a.x[1];
  }
}

TEST_F(MpcDefaultTrack, StartsOffTheLineByAMetreAndThreeTenthsOfARadian) {
  MpcCurv mpc(race_->vehicle, race_->mpc, race_->line, race_->track);
  MpcEstimate e = onLine(150, 1.0, 0.3);
  for (int i = 0; i < 5; ++i, e.t_s += 0.025) {
    const MpcPlan& p = mpc.step(e);
    ASSERT_TRUE(finitePlan(p));
    EXPECT_TRUE(p.ok) << statusText(p);
  }
  // the plan steers back onto the racing line within its horizon: in its second half it
  // passes within 0.3 m and 0.15 rad of the line (it may weave on: in this slow corner the
  // horizon's end is a heading of its own, not the line's)
  const MpcPlan& p = mpc.plan();
  const std::vector<double>& s = race_->line.s_m;
  const double lap_m = race_->track->length();
  double closest_n = INFINITY, closest_mu = INFINITY;
  for (std::size_t j = p.x.size() / 2; j < p.x.size(); ++j) {
    const double s_j = std::fmod(p.s_m[j], lap_m);
    const std::size_t k = std::min<std::size_t>(std::lower_bound(s.begin(), s.end(), s_j) - s.begin(), s.size() - 1);
    closest_n = std::min(closest_n, std::abs(p.x[j](X::kN) - race_->line.x[k](X::kN)));
    closest_mu = std::min(closest_mu, std::abs(p.x[j](X::kMu) - race_->line.x[k](X::kMu)));
  }
  EXPECT_LT(closest_n, 0.3) << "started 1 m off the line";
  EXPECT_LT(closest_mu, 0.15) << "started 0.3 rad off the line";
}

TEST_F(MpcDefaultTrack, InfeasibleInitialStateOutsideTheTrackGivesAFinitePlan) {
  MpcCurv mpc(race_->vehicle, race_->mpc, race_->line, race_->track);
  MpcEstimate e = onLine(100);
  e.x(X::kN) = race_->track->widthLeft(e.s_m) + 1.0;  // the whole car beyond the left edge
  for (int i = 0; i < 5; ++i, e.t_s += 0.025) {
    const MpcPlan& p = mpc.step(e);
    ASSERT_TRUE(finitePlan(p)) << "tick " << i << ": " << statusText(p);
  }
  EXPECT_GT(mpc.plan().max_violation, 0.0) << "the violated track row is reported";
  EXPECT_NE(violationName(mpc.plan()).find("track"), std::string::npos) << violationName(mpc.plan());
}

TEST_F(MpcDefaultTrack, InitialViolationIsRelaxedAndFadesOverTheConfiguredStages) {
  MpcSettings settings = race_->mpc;
  settings.relax_stages = 4;
  settings.relax_track_stages = 8;
  MpcCurv mpc(race_->vehicle, settings, race_->line, race_->track);
  MpcEstimate e = onLine(100);
  e.x(X::kN) = race_->track->widthLeft(e.s_m) + 0.3;  // the body 1 m beyond the planning band
  mpc.step(e);
  const MpcProblem& problem = mpc.problem();
  const model::ConstraintsT<double> g0 =
      model::pathConstraints(race_->vehicle, e.x, problem.path(0)).cwiseMax(0.0);
  const int row = model::G::kLeftPlus;
  ASSERT_GT(g0(row), 0.9);
  const int nz = model::kNz, ng = model::kNg;
  Eigen::VectorXd zl(nz), zh(nz), gl(ng), gh(ng);
  for (int k = 0; k < 10; ++k) {
    problem.stageBounds(k, zl, zh, gl, gh);
    const double track_fade = std::max(0.0, 1.0 - k / 8.0), grip_fade = std::max(0.0, 1.0 - k / 4.0);
    EXPECT_NEAR(gh(row), g0(row) * track_fade, 1e-12) << "stage " << k;
    for (int i = model::G::kEllipseFront; i < ng; ++i) EXPECT_NEAR(gh(i), g0(i) * grip_fade, 1e-12) << "row " << i;
  }
  // rows the state satisfies keep their bound
  problem.stageBounds(1, zl, zh, gl, gh);
  EXPECT_EQ(gh(model::G::kRightPlus), 0.0);
}

TEST_F(MpcDefaultTrack, StandingStartMovesOff) {
  MpcCurv mpc(race_->vehicle, race_->mpc, race_->line, race_->track);
  MpcEstimate e;
  e.s_m = 0.0;
  e.x.setZero();
  const MpcPlan& p = mpc.step(e);
  ASSERT_TRUE(finitePlan(p));
  EXPECT_TRUE(p.ok) << statusText(p);
  EXPECT_GT(p.x.back()(X::kVx), 3.0) << "the plan accelerates from standstill";
  const TargetTrajectory t = MpcCurv::targets(race_->vehicle, race_->mpc, p);
  EXPECT_EQ(t.size(), p.x.size());
  EXPECT_GT(*std::max_element(t.ax_mps2.begin(), t.ax_mps2.begin() + 5), 1.0);
}

TEST_F(MpcDefaultTrack, NoisyLowSpeedEstimatesGiveOneLaunchPlan) {
  // At 2 m/s a noisy v_y / r is a large, meaningless slip angle: tick after tick the plan must
  // still be the same launch, not a different manoeuvre for every noise sample.
  MpcCurv mpc(race_->vehicle, race_->mpc, race_->line, race_->track);
  const double noise[][2] = {{0.05, 0.01}, {-0.06, -0.012}, {0.04, -0.01}, {-0.05, 0.011}, {0.06, 0.0}};
  double s = 1.0, v_end_prev = -1.0;
  for (const auto& nz : noise) {
    MpcEstimate e;
    e.t_s = mpc.plan().t0_s + race_->mpc.stageTime_s();
    e.s_m = s;
    e.x.setZero();
    e.x(X::kVx) = 2.0;
    e.x(X::kVy) = nz[0];
    e.x(X::kR) = nz[1];
    const MpcPlan& p = mpc.step(e);
    ASSERT_TRUE(finitePlan(p));
    EXPECT_TRUE(p.ok) << statusText(p);
    EXPECT_GT(p.x[4](X::kVx), 2.5) << "the plan accelerates";
    EXPECT_GT(p.x.back()(X::kVx), 8.0) << "and keeps accelerating over the horizon";
    const TargetTrajectory t = MpcCurv::targets(race_->vehicle, race_->mpc, p);
    // (stage 0 holds the estimate's F_M = 0: only rolling resistance)
    EXPECT_GT(*std::min_element(t.ax_mps2.begin() + 2, t.ax_mps2.begin() + 6), 1.0) << "no braking in the launch";
    if (v_end_prev > 0.0) {
      EXPECT_NEAR(p.x.back()(X::kVx), v_end_prev, 1.5) << "the same launch as one tick before";
    }
    v_end_prev = p.x.back()(X::kVx);
    s += 0.05;
  }
}

TEST_F(MpcDefaultTrack, LowSpeedRestartHasHysteresis) {
  // From standstill every tick starts from the line until the dynamic speed; a car that has
  // rolled above it and dips below (latency, a slow corner exit) keeps its warm-started plan
  // down to the kinematic speed, so ticks near one threshold cannot alternate launch and plan.
  MpcCurv mpc(race_->vehicle, race_->mpc, race_->line, race_->track);
  const model::LowSpeedBlend& b = race_->mpc.low_speed;
  const double speeds[] = {0.5 * (b.v_kinematic_mps + b.v_dynamic_mps), b.v_dynamic_mps + 0.5,
                           0.5 * (b.v_kinematic_mps + b.v_dynamic_mps), 0.5 * b.v_kinematic_mps,
                           0.5 * (b.v_kinematic_mps + b.v_dynamic_mps)};
  const bool from_line[] = {true, false, false, true, true};
  double s = 5.0;
  for (int i = 0; i < 5; ++i) {
    MpcEstimate e;
    e.t_s = i * race_->mpc.stageTime_s();
    e.s_m = s;
    e.x.setZero();
    e.x(X::kVx) = speeds[i];
    const MpcPlan& p = mpc.step(e);
    EXPECT_EQ(p.reinitialised, from_line[i]) << "tick " << i << " at " << speeds[i] << " m/s";
    s += 0.1;
  }
}

TEST_F(MpcDefaultTrack, SubstepsOnlyOnSlowStagesAndTheirJacobiansMatchFiniteDifferences) {
  MpcCurv mpc(race_->vehicle, race_->mpc, race_->line, race_->track);
  MpcEstimate e;  // a standing start: the launch ramps the planned speed through the threshold
  e.s_m = 0.0;
  e.x.setZero();
  mpc.step(e);
  const MpcProblem& problem = mpc.problem();
  const double v_fine = race_->mpc.rk2_substeps_below_mps;
  int slow = -1, fast = -1;
  for (int k = 0; k < problem.stages(); ++k) {
    if (problem.substeps(k) == race_->mpc.rk2_substeps && slow < 0) slow = k;
    if (problem.substeps(k) == 1 && fast < 0) fast = k;
  }
  ASSERT_GE(slow, 0) << "a launch has slow stages";
  ASSERT_GE(fast, 0) << "the launch plan passes " << v_fine << " m/s within the horizon";
  // Dynamics Jacobian of a slow and a fast stage against central differences.
  const int nx = model::kNx, nz = model::kNz, ng = model::kNg;
  for (const int k : {slow, fast}) {
    const Eigen::VectorXd z = mpc.warmStart()[k];
    Eigen::VectorXd grad(nz), next(nx), g(ng), np(nx), nm(nx);
    Eigen::MatrixXd jn(nx, nz), jg(ng, nz);
    problem.evalStageJacobian(k, z, grad, jn, jg);
    double cost = 0.0, worst = 0.0;
    for (int j = 0; j < nz; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd zp = z, zm = z;
      zp(j) += h;
      zm(j) -= h;
      problem.evalStage(k, zp, cost, np, g);
      problem.evalStage(k, zm, cost, nm, g);
      worst = std::max(worst, ((np - nm) / (2.0 * h) - jn.col(j)).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-5) << "stage " << k << " with " << problem.substeps(k) << " RK2 steps";
  }
}

TEST_F(MpcDefaultTrack, ConstraintCurvatureEqualsTheFullStageHessianAndFiniteDifferences) {
  // The SQP's curvature (cost + lam_g^T g, differentiated part by part in the states each part
  // depends on) against the whole stage's second-order pass, and its state block against central
  // differences of the exact gradient, on a cornering stage with every multiplier non-zero.
  MpcCurv mpc(race_->vehicle, race_->mpc, race_->line, race_->track);
  int corner = 0;
  for (int k = 0; k < race_->line.size(); ++k)
    if (std::abs(race_->line.x[k](X::kR)) > std::abs(race_->line.x[corner](X::kR))) corner = k;
  mpc.step(onLine(corner));
  const MpcProblem& problem = mpc.problem();
  const int nx = model::kNx, nz = model::kNz, ng = model::kNg;
  Eigen::VectorXd lam(ng);
  for (int i = 0; i < ng; ++i) lam(i) = 0.3 + 0.1 * i;
  for (const int k : {0, 10, 25}) {
    const Eigen::VectorXd z = mpc.warmStart()[k];
    Eigen::MatrixXd curvature(nz, nz), full(nz, nz);
    problem.evalStageCurvature(k, z, lam, curvature);
    problem.evalStageHessian(k, z, 1.0, Eigen::VectorXd::Zero(nx), lam, full);
    EXPECT_LT((curvature - full).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + full.cwiseAbs().maxCoeff())) << "stage " << k;
    // gradient of cost + lam^T g in the states, from the exact Jacobians
    const auto gradient = [&](const Eigen::VectorXd& zz) {
      Eigen::VectorXd grad(nz);
      Eigen::MatrixXd jn(nx, nz), jg(ng, nz);
      problem.evalStageJacobian(k, zz, grad, jn, jg);
      return Eigen::VectorXd(grad + jg.transpose() * lam);
    };
    double worst = 0.0;
    for (int j = 0; j < nx; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd zp = z, zm = z;
      zp(j) += h;
      zm(j) -= h;
      const Eigen::VectorXd fd = (gradient(zp) - gradient(zm)) / (2.0 * h);
      worst = std::max(worst, (fd.head(nx) - curvature.col(j).head(nx)).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-5 * (1.0 + full.cwiseAbs().maxCoeff())) << "stage " << k;
  }
}

TEST(MpcSettingsFile, BadKeysNameFileAndLine) {
  std::ifstream in(std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "  stages_1: 40";
  text.replace(text.find(key), key.size(), key + "\n  bogus: 1");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("bogus"), '\n'));
  const test::TempDir dir;
  const std::string path = dir.write("mpc_bad.yaml", text);
  try {
    loadMpcSettings(path);
    FAIL() << "accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(std::string(e.what()).find("bogus"), std::string::npos);
  }
}

TEST(MpcSettingsFile, KeyThatIsNotANameIsBadInput) {
  // Found by fuzzing: a list as a key made yaml-cpp's bad conversion escape both loaders of
  // the file (MPC-Curv's and the safety layer's).
  std::ifstream in(std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = "? [horizon]\n: 1\n" + text;
  const test::TempDir dir;
  const std::string path = dir.write("mpc_list_key.yaml", text);
  for (int loader = 0; loader < 2; ++loader) {
    try {
      if (loader == 0) loadMpcSettings(path);
      else loadEmergencySettings(path, 3);
      ADD_FAILURE() << "accepted a list as a key";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), 1);
      EXPECT_NE(e.message().find("is not a name"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace codrive::planning
