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

namespace codrive::planning {
namespace {

std::string bundledText(const std::string& relative) {
  std::ifstream in(testing::bundledFile(relative));
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Writes `text` with `key_line` followed by `added` and returns the path and the added line's number.
std::pair<std::string, int> withLineAfter(std::string text, const std::string& key_line, const std::string& added,
                                          const std::string& name) {
  const std::size_t at = text.find(key_line);
  EXPECT_NE(at, std::string::npos) << key_line;
  text.replace(at, key_line.size(), key_line + "\n" + added);
  const int line = 2 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return {path, line};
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
  const auto [path, line] =
      withLineAfter(bundledText("config/tro.yaml"), "  vx_min_mps: 3.0", "  vx_max_mps: 90.0", "tro_bogus.yaml");
  try {
    loadTroSettings(path);
    FAIL() << "accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(e.message().find("vx_max_mps"), std::string::npos) << e.what();
  }
}

TEST(SettingsFiles, TroFileWithAnUnknownSolverNamesItsLine) {
  std::string text = bundledText("config/tro.yaml");
  const std::string key = "  name: codrive";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "  name: cplex");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::string path = ::testing::TempDir() + "/tro_cplex.yaml";
  std::ofstream(path) << text;
  try {
    loadTroSettings(path);
    FAIL() << "accepted an unknown solver";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(e.message().find("cplex"), std::string::npos) << e.what();
  }
}

TEST(SettingsFiles, TroFileWithAMissingOrOutOfRangeValueNamesIt) {
  std::string text = bundledText("config/tro.yaml");
  const std::string key = "  q_beta_prad2: 1.0";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::string path = ::testing::TempDir() + "/tro_negative.yaml";
  std::ofstream(path) << text.substr(0, at) + "  q_beta_prad2: -1.0" + text.substr(at + key.size());
  try {
    loadTroSettings(path);
    FAIL() << "accepted a negative weight";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n')));
    EXPECT_NE(e.message().find("q_beta_prad2"), std::string::npos) << e.what();
  }
  const std::string missing = ::testing::TempDir() + "/tro_missing.yaml";
  std::ofstream(missing) << text.substr(0, at) + text.substr(at + key.size() + 1);
  try {
    loadTroSettings(missing);
    FAIL() << "accepted a missing weight";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("q_beta_prad2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace codrive::planning
