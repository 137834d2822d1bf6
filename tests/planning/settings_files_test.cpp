// The tuning files are the one source of the stack's settings: the structs hold no tuning of
// their own (NaN or 0 until loaded), the shipped files fill every field, and a bad file names
// its line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.hpp"
#include "planning/mpc_settings.hpp"
#include "planning/tro_settings.hpp"
#include "support/bundled_tro.hpp"
#include "support/temp_dir.hpp"

namespace codrive::planning {
namespace {

std::string bundledText(const std::string& relative) {
  std::ifstream in(testing::bundledFile(relative));
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The shipped TRO file with the line that starts with `key_line` replaced by `replacement` ("" drops
/// it) must be refused with an InputError that names the file, the line (-1: any) and `word`.
void expectTroFileRefused(const std::string& key_line, const std::string& replacement, int expected_line,
                          const std::string& word, const std::string& name) {
  const std::string text = bundledText("config/tro.yaml");
  const std::size_t at = text.find(key_line);
  ASSERT_NE(at, std::string::npos) << key_line;
  const std::string edited = text.substr(0, at) + (replacement.empty() ? "" : replacement + "\n") +
                             text.substr(text.find('\n', at) + 1);
  const test::TempDir dir;
  const std::string path = dir.write(name, edited);
  try {
    loadTroSettings(path);
    ADD_FAILURE() << "accepted: " << (replacement.empty() ? "no " + key_line : replacement);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    if (expected_line > 0) {
      EXPECT_EQ(e.line(), expected_line) << e.what();
    }
    EXPECT_NE(e.message().find(word), std::string::npos) << e.what();
  }
}

/// The 1-based line of the shipped TRO file that starts with `key_line`.
int troLineOf(const std::string& key_line) {
  const std::string text = bundledText("config/tro.yaml");
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find(key_line), '\n'));
}

TEST(SettingsFiles, TheStructsHoldNoTuningOfTheirOwn) {
  const MpcSettings mpc;
  EXPECT_EQ(mpc.horizon, 0);
  EXPECT_TRUE(std::isnan(mpc.rate_hz));
  EXPECT_TRUE(std::isnan(mpc.time_scaling));
  EXPECT_TRUE(std::isnan(mpc.terminal_n_band_m));
  EXPECT_TRUE(std::isnan(mpc.soft_terminal_lin));
  EXPECT_TRUE(std::isnan(mpc.weights.q_n));
  const TroSettings tro;
  EXPECT_TRUE(std::isnan(tro.vx_min_mps));
  EXPECT_TRUE(tro.solver.empty());
  EXPECT_TRUE(std::isnan(tro.weights.r_ddelta));
  EXPECT_TRUE(std::isnan(tro.weights.q_beta));
}

TEST(SettingsFiles, ShippedMpcFileFillsEveryTuning) {
  const MpcSettings s = loadMpcSettings(testing::bundledFile("config/mpc.yaml"));
  EXPECT_EQ(s.horizon, 40);  // the paper's T
  EXPECT_DOUBLE_EQ(s.rate_hz, 40.0);
  EXPECT_DOUBLE_EQ(s.stageTime_s(), 1.5 / 40.0);  // sigma = 1.5
  for (double v : {s.rk2_substeps_below_mps, s.terminal_n_band_m, s.soft_track_lin, s.soft_track_quad,
                   s.soft_ellipse_lin, s.soft_ellipse_quad, s.soft_terminal_lin, s.soft_terminal_quad, s.weights.r_dfm,
                   s.weights.r_ddelta, s.weights.r_mtv, s.weights.q_beta, s.weights.q_n, s.sqp.time_limit_s,
                   s.sqp.hessian_floor, s.sqp.step_tolerance, s.sqp.qp.tol_stationarity, s.sqp.qp.tol_complementarity})
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_GT(s.rk2_substeps, 0);
  EXPECT_GT(s.reinit_after_failures, 0);
  EXPECT_GT(s.sqp_iterations_low_speed, 0);
}

TEST(SettingsFiles, ShippedTroFileFillsEveryTuning) {
  const TroSettings& s = testing::bundledTro();
  EXPECT_EQ(s.solver, "codrive");
  EXPECT_TRUE(s.ipopt_fallback);
  EXPECT_TRUE(s.trim_initial_guess);
  EXPECT_DOUBLE_EQ(s.vx_min_mps, 3.0);
  EXPECT_DOUBLE_EQ(s.weights.q_n, 0.0);  // TRO follows no reference line
  for (double v : {s.weights.r_dfm, s.weights.r_ddelta, s.weights.r_mtv, s.weights.q_beta}) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GT(v, 0.0);
  }
  EXPECT_LT(s.ocp_ipm.tolerance, s.ocp_ipm.acceptable_tolerance);
  EXPECT_GT(s.ocp_ipm.max_iterations, 100);
  EXPECT_GT(s.ipopt.max_iterations, 100);
  // the speed limit, the stack and the centre-line run are the caller's
  EXPECT_TRUE(std::isinf(s.vmax_mps));
  EXPECT_TRUE(s.torque_vectoring);
  EXPECT_FALSE(s.centre_line_only);
}

TEST(SettingsFiles, TroFileWithAnUnknownKeyNamesItsLine) {
  const std::string key = "  vx_min_mps: 3.0";
  expectTroFileRefused(key, key + "\n  vx_max_mps: 90.0", troLineOf(key) + 1, "vx_max_mps", "tro_bogus.yaml");
}

TEST(SettingsFiles, TroFileWithAnUnknownSolverNamesItsLine) {
  const std::string key = "  name: codrive";
  expectTroFileRefused(key, "  name: cplex", troLineOf(key), "cplex", "tro_cplex.yaml");
}

TEST(SettingsFiles, TroFileWithAMissingOrOutOfRangeValueNamesIt) {
  const std::string key = "  q_beta_prad2: 1.0";
  expectTroFileRefused(key, "  q_beta_prad2: -1.0", troLineOf(key), "q_beta_prad2", "tro_negative.yaml");
  expectTroFileRefused(key, "", -1, "q_beta_prad2", "tro_missing.yaml");
}

}  // namespace
}  // namespace codrive::planning
