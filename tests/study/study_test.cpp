// The study's pieces without running a car: its config loader, the draws (run i is the same car
// whatever else), the perturbed plant, and the merge of shards (exact, and refusing foreign shards).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "report/summary_writer.hpp"
#include "sim/car/car_params.hpp"
#include "study/perturbation.hpp"
#include "study/study.hpp"
#include "study/study_config.hpp"
#include "support/temp_dir.hpp"

namespace codrive::study {
namespace {

using nlohmann::json;

/// This process's own scratch directory, removed at its exit: the same test of another checkout
/// running at the same time writes files of the same names.
const std::string& scratch() {
  static const codrive::test::TempDir dir("study_config");
  static const std::string path = dir.path();
  return path;
}

std::string bundledText() {
  std::ifstream in(CODRIVE_STUDY_YAML);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string writeTemp(const std::string& text) {
  const std::string path = scratch() + "/study_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
  std::ofstream(path) << text;
  return path;
}

int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) return -1;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

/// Loading `text` fails with InputError at `line` (0: any line) and a message containing `what`.
void expectError(const std::string& text, int line, const std::string& what) {
  const std::string path = writeTemp(text);
  try {
    loadStudyConfig(path);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(StudyConfig, BundledRangesAreTheStudysRanges) {
  const StudyConfig c = loadStudyConfig(CODRIVE_STUDY_YAML);
  ASSERT_EQ(c.ranges.size(), rangeNames().size());
  EXPECT_DOUBLE_EQ(c.range("mass_rel_1").min, -0.10);
  EXPECT_DOUBLE_EQ(c.range("mass_rel_1").max, 0.10);
  EXPECT_DOUBLE_EQ(c.range("yaw_inertia_rel_1").max, 0.15);
  EXPECT_DOUBLE_EQ(c.range("peak_friction_rel_1").min, -0.35);
  EXPECT_DOUBLE_EQ(c.range("peak_friction_rel_1").max, 0.10);
  EXPECT_DOUBLE_EQ(c.range("load_sensitivity_1").min, -0.25);
  EXPECT_DOUBLE_EQ(c.range("load_sensitivity_1").max, -0.05);
  EXPECT_DOUBLE_EQ(c.range("cog_shift_m").max, 0.05);
  EXPECT_DOUBLE_EQ(c.range("lift_rel_1").min, -0.15);
  EXPECT_DOUBLE_EQ(c.range("steering_dead_time_s").min, 0.010);
  EXPECT_DOUBLE_EQ(c.range("steering_dead_time_s").max, 0.050);
  EXPECT_DOUBLE_EQ(c.range("sensor_latency_s").min, 0.005);
  EXPECT_DOUBLE_EQ(c.range("sensor_latency_s").max, 0.025);
  EXPECT_DOUBLE_EQ(c.range("sensor_unstamped_latency_s").min, 0.0);
  EXPECT_DOUBLE_EQ(c.range("sensor_unstamped_latency_s").max, 0.010);
  EXPECT_EQ(c.mpc_computation_delay, "fixed");
  // the wider study's axes (their reasons in study.yaml and docs/study.md)
  const std::pair<const char*, std::pair<double, double>> wider[] = {
      {"tyre_b_rel_1", {-0.15, 0.15}},          {"tyre_c_rel_1", {-0.08, 0.08}},
      {"tyre_e_shift_1", {-0.30, 0.30}},        {"relaxation_length_long_rel_1", {-0.30, 0.50}},
      {"relaxation_length_lat_rel_1", {-0.30, 0.50}}, {"steering_rate_rel_1", {-0.30, 0.10}},
      {"steering_bandwidth_rel_1", {-0.30, 0.20}},    {"torque_bus_latency_s", {0.002, 0.006}},
      {"motor_time_constant_rel_1", {-0.40, 1.00}},   {"mpc_computation_time_s", {0.002, 0.015}},
      {"sensor_noise_scale_1", {0.5, 2.0}},      {"yaw_rate_bias_radps", {-0.005, 0.005}},
      {"vy_bias_mps", {-0.07, 0.07}},            {"ax_bias_mps2", {-0.15, 0.15}},
      {"aero_balance_shift_1", {-0.05, 0.05}},   {"drag_rel_1", {-0.15, 0.15}},
      {"charge_power_rel_1", {-0.50, 0.25}}};
  for (const auto& [name, range] : wider) {
    EXPECT_DOUBLE_EQ(c.range(name).min, range.first) << name;
    EXPECT_DOUBLE_EQ(c.range(name).max, range.second) << name;
  }
  // every plant axis varies, no map axis: the corners design's 26 factors
  EXPECT_EQ(c.varyingRanges().size(), 26u);
  EXPECT_FALSE(c.perturbsMap());
  EXPECT_EQ(c.tuning_seed_min, 1000u);
  EXPECT_EQ(c.tuning_seed_max, 1019u);
}

TEST(StudyConfig, TuningSeedsAreApartFromReportingSeeds) {
  const StudyConfig c = loadStudyConfig(CODRIVE_STUDY_YAML);
  EXPECT_EQ(c.seedPurpose(1), "reporting");  // the default seed
  EXPECT_EQ(c.seedPurpose(999), "reporting");
  EXPECT_EQ(c.seedPurpose(1000), "tuning");
  EXPECT_EQ(c.seedPurpose(1019), "tuning");
  EXPECT_EQ(c.seedPurpose(1020), "reporting");
  // strict like the ranges: missing, unknown, not whole, negative, max below min
  const std::string t = bundledText();
  auto replaced = [&t](const std::string& from, const std::string& to) {
    std::string s = t;
    EXPECT_NE(s.find(from), std::string::npos) << from;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  expectError(t.substr(0, t.find("tuning_seeds:")), 0, "tuning_seeds");
  {
    const std::string s = replaced("  max: 1019\n", "  max: 1019\n  step: 1\n");
    expectError(s, lineOf(s, "step: 1"), "step");
  }
  {
    const std::string s = replaced("  min: 1000\n", "  min: 1000.5\n");
    expectError(s, lineOf(s, "min: 1000.5"), "tuning_seeds.min");
  }
  {
    const std::string s = replaced("  min: 1000\n", "  min: -3\n");
    expectError(s, lineOf(s, "min: -3"), "tuning_seeds.min");
  }
  {
    const std::string s = replaced("  max: 1019\n", "  max: 10\n");
    expectError(s, lineOf(s, "max: 10\n"), "max is below min");
  }
  {
    const std::string s = replaced("tuning_seeds:\n  min: 1000\n", "tuning_seeds:\n");
    expectError(s, 0, "tuning_seeds.min");
  }
}

TEST(StudyConfig, KeyThatIsNotANameIsBadInput) {
  // Found by fuzzing: a map as a key made yaml-cpp's bad conversion escape the loader.
  const std::string t = bundledText();
  const std::string s = t.substr(0, t.find("perturbation:\n") + 14) + "  {mass: 1}: 2\n" +
                        t.substr(t.find("perturbation:\n") + 14);
  expectError(s, lineOf(s, "{mass: 1}"), "a key of 'perturbation' is not a name");
}

TEST(StudyConfig, ErrorsNameFileLineAndKey) {
  const std::string t = bundledText();
  auto replaced = [&t](const std::string& from, const std::string& to) {
    std::string s = t;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  // unknown key inside a range, and at the top
  {
    const std::string s = replaced("  mass_rel_1:  ", "  mass_rel_1:\n    mean: 0.0\n  ");
    expectError(s, 0, "mean");
  }
  expectError(t + "extra_key: 1\n", lineOf(t + "extra_key: 1\n", "extra_key"), "extra_key");
  // duplicate key
  {
    const std::string s = replaced("perturbation:\n", "perturbation:\n  lift_rel_1:\n    min: 0.0\n    max: 0.1\n");
    const int second = static_cast<int>(std::count(s.begin(), s.begin() + s.rfind("  lift_rel_1:"), '\n')) + 1;
    expectError(s, second, "duplicate");  // at its second occurrence
  }
  // missing range and missing bound
  {
    const std::string from = "  cog_shift_m:";
    std::string s = t;
    const std::size_t a = s.find(from), b = s.find("  lift_rel_1:");
    s.erase(a, b - a);
    expectError(s, 0, "cog_shift_m");
  }
  expectError(replaced("    min: -0.25\n", ""), 0, "load_sensitivity_1.min");
  // out of range, min above max, a bad mode
  {
    const std::string s = replaced("    max: 0.050", "    max: 5.0");
    expectError(s, lineOf(s, "max: 5.0"), "steering_dead_time_s");
  }
  {
    const std::string s = replaced("    min: -0.15              #     least", "    min: 0.5              #     least");
    expectError(s, lineOf(s, "yaw_inertia_rel_1") + 2, "below min");
  }
  {
    const std::string s = replaced("mpc_computation_delay: fixed", "mpc_computation_delay: sometimes");
    expectError(s, lineOf(s, "mpc_computation_delay: sometimes"), "fixed or off");
  }
}

TEST(StudyDraw, RunIDependsOnSeedAndIdOnly) {
  const StudyConfig c = loadStudyConfig(CODRIVE_STUDY_YAML);
  // the draw takes no run count, thread count or shard: run i is (seed, i) alone
  const RunDraw a = drawRun(c, 7, 3), b = drawRun(c, 7, 3);
  EXPECT_EQ(a.noise_seed, b.noise_seed);
  EXPECT_EQ(a.values, b.values);
  EXPECT_NE(drawRun(c, 7, 4).values, a.values);
  EXPECT_NE(drawRun(c, 8, 3).values, a.values);
  EXPECT_NE(drawRun(c, 7, 4).noise_seed, a.noise_seed);
  // every value inside its range, and the ranges are covered
  for (int i = 0; i < 400; ++i) {
    const RunDraw d = drawRun(c, 1, i);
    ASSERT_EQ(d.values.size(), rangeNames().size());
    for (const auto& [name, v] : d.values) {
      EXPECT_GE(v, c.range(name).min) << name;
      EXPECT_LE(v, c.range(name).max) << name;
    }
  }
  double lo = 1.0, hi = -1.0;
  for (int i = 0; i < 400; ++i) {
    const double m = drawRun(c, 1, i).value("mass_rel_1");
    lo = std::min(lo, m);
    hi = std::max(hi, m);
  }
  EXPECT_LT(lo, -0.09);
  EXPECT_GT(hi, 0.09);
  // golden values: the stream must not change between builds or standard libraries
  EXPECT_EQ(drawRun(c, 1, 0).noise_seed, 6791897765849424158ull);
  EXPECT_DOUBLE_EQ(drawRun(c, 1, 0).value("mass_rel_1"), 0.0887128461729709);
}

TEST(StudyDraw, TheUnstampedLatencyIsAtMostTheRunsSensorLatency) {
  StudyConfig c = loadStudyConfig(CODRIVE_STUDY_YAML);
  const sim::CarParams nominal = sim::loadCarParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  // short sensor latencies, long unstamped ones: every draw is clamped to its run's sensors_s
  for (Range& r : c.ranges) {
    if (r.name == "sensor_latency_s") r = {r.name, 0.002, 0.004};
    if (r.name == "sensor_unstamped_latency_s") r = {r.name, 0.003, 0.010};
  }
  int clamped = 0;
  for (int i = 0; i < 50; ++i) {
    const RunDraw d = drawRun(c, 1, i);
    const sim::CarParams p = perturbedPlant(nominal, d, c);
    EXPECT_LE(p.delays.sensors_unstamped_s, p.delays.sensors_s) << i;
    EXPECT_GE(p.delays.sensors_unstamped_s, std::min(0.003, p.delays.sensors_s)) << i;
    clamped += p.delays.sensors_unstamped_s == p.delays.sensors_s;
  }
  EXPECT_GT(clamped, 25) << "most draws above the run's sensor latency";
  // a new range is drawn last: the earlier ranges of run i are what they were (the map's ranges
  // came after the unstamped latency, the wider study's after the map's)
  ASSERT_EQ(rangeNames().size(), 30u);
  EXPECT_EQ(rangeNames()[8], "sensor_unstamped_latency_s");
  EXPECT_EQ(rangeNames()[12], "map_colour_errors");
  EXPECT_EQ(rangeNames()[13], "tyre_b_rel_1");
  EXPECT_EQ(rangeNames().back(), "charge_power_rel_1");
}

TEST(StudyDraw, PerturbsThePlantAsConfigured) {
  const StudyConfig c = loadStudyConfig(CODRIVE_STUDY_YAML);
  const sim::CarParams nominal = sim::loadCarParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  const RunDraw d = drawRun(c, 5, 2);
  const sim::CarParams p = perturbedPlant(nominal, d, c);
  EXPECT_DOUBLE_EQ(p.chassis.mass_kg, nominal.chassis.mass_kg * (1.0 + d.value("mass_rel_1")));
  EXPECT_DOUBLE_EQ(p.chassis.yaw_inertia_kgm2, nominal.chassis.yaw_inertia_kgm2 * (1.0 + d.value("yaw_inertia_rel_1")));
  const double mu = 1.0 + d.value("peak_friction_rel_1");
  EXPECT_DOUBLE_EQ(p.tyre.longitudinal.d_1, nominal.tyre.longitudinal.d_1 * mu);
  EXPECT_DOUBLE_EQ(p.tyre.lateral.d_1, nominal.tyre.lateral.d_1 * mu);
  EXPECT_DOUBLE_EQ(p.tyre.load_sensitivity_1, d.value("load_sensitivity_1"));
  EXPECT_NEAR(p.chassis.wheelbase_m(), nominal.chassis.wheelbase_m(), 1e-12);
  EXPECT_DOUBLE_EQ(p.chassis.lf_m, nominal.chassis.lf_m - d.value("cog_shift_m"));
  EXPECT_DOUBLE_EQ(p.aero.lift_coeff_ns2pm2, nominal.aero.lift_coeff_ns2pm2 * (1.0 + d.value("lift_rel_1")));
  EXPECT_DOUBLE_EQ(p.delays.steering_s, d.value("steering_dead_time_s"));
  EXPECT_DOUBLE_EQ(p.delays.sensors_s, d.value("sensor_latency_s"));
  EXPECT_DOUBLE_EQ(p.delays.sensors_unstamped_s, std::min(d.value("sensor_unstamped_latency_s"), p.delays.sensors_s));
  // the wider study's axes, each where study.yaml says
  const std::pair<const sim::MagicFormulaParams*, const sim::MagicFormulaParams*> directions[] = {
      {&p.tyre.longitudinal, &nominal.tyre.longitudinal}, {&p.tyre.lateral, &nominal.tyre.lateral}};
  for (const auto& [perturbed, unperturbed] : directions) {
    const sim::MagicFormulaParams &a = *perturbed, &n = *unperturbed;
    EXPECT_DOUBLE_EQ(a.b_1, n.b_1 * (1.0 + d.value("tyre_b_rel_1")));
    EXPECT_DOUBLE_EQ(a.c_1, n.c_1 * (1.0 + d.value("tyre_c_rel_1")));
    EXPECT_DOUBLE_EQ(a.e_1, n.e_1 + d.value("tyre_e_shift_1"));
  }
  EXPECT_DOUBLE_EQ(p.tyre.relaxation_length_long_m,
                   nominal.tyre.relaxation_length_long_m * (1.0 + d.value("relaxation_length_long_rel_1")));
  EXPECT_DOUBLE_EQ(p.tyre.relaxation_length_lat_m,
                   nominal.tyre.relaxation_length_lat_m * (1.0 + d.value("relaxation_length_lat_rel_1")));
  EXPECT_DOUBLE_EQ(p.steering.rate_max_radps, nominal.steering.rate_max_radps * (1.0 + d.value("steering_rate_rel_1")));
  EXPECT_DOUBLE_EQ(p.steering.natural_frequency_radps,
                   nominal.steering.natural_frequency_radps * (1.0 + d.value("steering_bandwidth_rel_1")));
  EXPECT_DOUBLE_EQ(p.delays.torque_bus_s, d.value("torque_bus_latency_s"));
  EXPECT_DOUBLE_EQ(p.powertrain.torque_time_constant_s,
                   nominal.powertrain.torque_time_constant_s * (1.0 + d.value("motor_time_constant_rel_1")));
  EXPECT_DOUBLE_EQ(p.delays.mpc_computation_s, d.value("mpc_computation_time_s"));  // fixed: the drawn value
  const double noise = d.value("sensor_noise_scale_1");
  EXPECT_DOUBLE_EQ(p.sensors.noise_pos_m, nominal.sensors.noise_pos_m * noise);
  EXPECT_DOUBLE_EQ(p.sensors.noise_yaw_rate_radps, nominal.sensors.noise_yaw_rate_radps * noise);
  EXPECT_DOUBLE_EQ(p.sensors.noise_omega_radps, nominal.sensors.noise_omega_radps * noise);
  EXPECT_DOUBLE_EQ(p.sensors.vy_bias_sigma_mps, nominal.sensors.vy_bias_sigma_mps * noise);
  EXPECT_DOUBLE_EQ(p.sensors.velocity_filter_time_s, nominal.sensors.velocity_filter_time_s);  // not a noise
  EXPECT_DOUBLE_EQ(p.sensors.yaw_rate_bias_radps, d.value("yaw_rate_bias_radps"));
  EXPECT_DOUBLE_EQ(p.sensors.vy_bias_mps, d.value("vy_bias_mps"));
  EXPECT_DOUBLE_EQ(p.sensors.ax_bias_mps2, d.value("ax_bias_mps2"));
  EXPECT_DOUBLE_EQ(p.aero.balance_front_1, nominal.aero.balance_front_1 + d.value("aero_balance_shift_1"));
  EXPECT_DOUBLE_EQ(p.aero.drag_coeff_ns2pm2, nominal.aero.drag_coeff_ns2pm2 * (1.0 + d.value("drag_rel_1")));
  EXPECT_DOUBLE_EQ(p.powertrain.charge_power_max_w,
                   nominal.powertrain.charge_power_max_w * (1.0 + d.value("charge_power_rel_1")));
  StudyConfig off = c;
  off.mpc_computation_delay = "off";
  EXPECT_DOUBLE_EQ(perturbedPlant(nominal, d, off).delays.mpc_computation_s, 0.0);
}

TEST(StudyDraw, EveryAxisAtItsNominalValueLeavesThePlantAsItIs) {
  const StudyConfig c = loadStudyConfig(CODRIVE_STUDY_YAML);
  const sim::CarParams nominal = sim::loadCarParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  RunDraw d = drawRun(c, 1, 0);
  for (auto& [name, value] : d.values) value = nominalValue(name, nominal);
  EXPECT_EQ(report::carParamsJson(perturbedPlant(nominal, d, c)), report::carParamsJson(nominal));
  // and each axis alone moves the plant
  for (auto& [name, value] : d.values) {
    if (name.rfind("map_", 0) == 0) continue;  // the map's, not the plant's
    const double keep = value;
    value = c.range(name).max != keep ? c.range(name).max : c.range(name).min;
    EXPECT_NE(report::carParamsJson(perturbedPlant(nominal, d, c)), report::carParamsJson(nominal)) << name;
    value = keep;
  }
}

TEST(StudyDraw, ShapesAreKeptWhereTheTyreModelHoldsThem) {
  StudyConfig c = loadStudyConfig(CODRIVE_STUDY_YAML);
  const sim::CarParams nominal = sim::loadCarParams(std::string(CODRIVE_DATA_DIR) + "/config/vehicle.yaml");
  RunDraw d = drawRun(c, 1, 0);
  for (auto& [name, value] : d.values) {
    if (name == "tyre_c_rel_1") value = 0.25;        // 1.38 x 1.25 = 1.725: inside (1, 2)
    if (name == "tyre_e_shift_1") value = 1.0;       // -0.58 + 1 = 0.42
    if (name == "aero_balance_shift_1") value = 0.3;  // 0.45 + 0.3 = 0.75
  }
  sim::CarParams p = perturbedPlant(nominal, d, c);
  EXPECT_DOUBLE_EQ(p.tyre.lateral.c_1, 1.38 * 1.25);
  EXPECT_DOUBLE_EQ(p.tyre.lateral.e_1, -0.58 + 1.0);
  EXPECT_DOUBLE_EQ(p.aero.balance_front_1, 0.75);
  // a car of its own whose C or E is near the model's bounds stays within them
  sim::CarParams edge = nominal;
  edge.tyre.lateral.c_1 = 1.9;
  edge.tyre.lateral.e_1 = 0.9;
  edge.aero.balance_front_1 = 0.9;
  p = perturbedPlant(edge, d, c);
  EXPECT_DOUBLE_EQ(p.tyre.lateral.c_1, 1.9999);
  EXPECT_DOUBLE_EQ(p.tyre.lateral.e_1, 0.99);
  EXPECT_DOUBLE_EQ(p.aero.balance_front_1, 1.0);
}

/// A synthetic study of `runs` runs (both stacks) as shard k of m.
json fakeShard(int runs, int k, int m, std::uint64_t seed = 1) {
  const StudyConfig c = loadStudyConfig(CODRIVE_STUDY_YAML);
  json settings = {{"track", "t"},   {"track_length_m", 100.0}, {"laps", 2},
                   {"runs", runs},   {"seed", seed},            {"stacks", {"full", "baseline"}},
                   {"noise", true},  {"ranges", rangesJson(c)}, {"shard", {{"index", k}, {"count", m}}}};
  json list = json::array();
  for (int i = runs - 1; i >= 0; --i) {  // out of order on purpose
    if (i % m != k - 1) continue;
    for (const char* stack : {"baseline", "full"}) {
      const bool ok = (i + (stack[0] == 'f')) % 3 != 0;
      json r = {{"id", i},
                {"stack", stack},
                {"completed", ok},
                {"left_track", !ok},
                {"best_lap_s", 20.0 + 0.1 * i + (stack[0] == 'b' ? 1.0 : 0.0)},
                {"mpc_max_ms", 3.0 + k}};
      list.push_back(r);
    }
  }
  return assembleStudy(settings, list, {{"full", 19.0}, {"baseline", 19.5}}, {{"wall_time_s", 1.0 * k}});
}

TEST(StudyMerge, ShardsMergeIntoTheUnshardedStudy) {
  const json whole = fakeShard(7, 1, 1);
  for (int m : {2, 3, 7, 9}) {
    std::vector<std::pair<std::string, json>> shards;
    for (int k = m; k >= 1; --k) shards.emplace_back("shard" + std::to_string(k), fakeShard(7, k, m));
    json merged = mergeStudies(shards);
    json a = whole;
    a.erase("timing");
    merged.erase("timing");
    for (json* j : {&a, &merged})
      for (json& r : (*j)["runs"]) r.erase("mpc_max_ms");
    EXPECT_EQ(merged, a) << "M = " << m;
  }
  const json& full = whole.at("stacks").at("full");
  EXPECT_EQ(full.at("runs"), 7);
  EXPECT_EQ(whole.at("runs").front().at("stack"), "full");  // sorted by id, then stack order
  EXPECT_EQ(whole.at("runs").front().at("id"), 0);
}

TEST(StudyMerge, RefusesShardsOfAnotherStudyAndIncompleteSets) {
  auto expectRefused = [](const std::vector<std::pair<std::string, json>>& shards, const std::string& what) {
    try {
      mergeStudies(shards);
      ADD_FAILURE() << "merged: " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expectRefused({{"a", fakeShard(4, 1, 2)}, {"b", fakeShard(4, 2, 2, 9)}}, "another study");
  expectRefused({{"a", fakeShard(4, 1, 2)}, {"b", fakeShard(5, 2, 2)}}, "another study");
  expectRefused({{"a", fakeShard(4, 1, 2)}, {"b", fakeShard(4, 1, 2)}}, "twice");
  expectRefused({{"a", fakeShard(4, 1, 3)}, {"b", fakeShard(4, 2, 3)}}, "3 missing");
  expectRefused({{"a", fakeShard(4, 1, 2)}, {"b", fakeShard(4, 2, 3)}}, "shard of 3");
}

}  // namespace
}  // namespace codrive::study
