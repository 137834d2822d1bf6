// codrive study and codrive study merge on the command line: a tiny study, its shards merged into
// exactly the unsharded result (run i the same car whatever the threads and the sharding), bad
// input and mismatched shards (exit 2); and scripts/slurm_study.sh through a single-node Slurm
// started here (and through GNU parallel).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "support/temp_dir.hpp"

namespace {

using nlohmann::json;

/// This process's own scratch directory, removed at its exit: the same test of another checkout
/// running at the same time writes files of the same names.
const std::string& scratch() {
  static const codrive::test::TempDir dir("study_cli");
  static const std::string path = dir.path();
  return path;
}

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

/// Runs `cmd` under sh, its output captured. The tools it starts (GNU parallel, Slurm's daemons and
/// jobs) have the scratch directory as TMPDIR and HOME: their temporary files and ~/.parallel stay
/// in it.
Result sh(const std::string& cmd, int timeout_s = 120) {
  const std::string out_file = scratch() + "/study_cli_out_" + testName() + ".txt";
  const std::string err_file = scratch() + "/study_cli_err_" + testName() + ".txt";
  const std::string env = "env TMPDIR=" + scratch() + " HOME=" + scratch() + " ";
  const int raw = std::system(
      (env + "timeout " + std::to_string(timeout_s) + " " + cmd + " >" + out_file + " 2>" + err_file).c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  const auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

Result codrive(const std::string& args) { return sh(std::string(CODRIVE_BINARY) + " " + args); }

std::string dir(const std::string& name) {
  const std::string d = scratch() + "/study_cli_" + testName() + "_" + name;
  std::filesystem::remove_all(d);
  return d;
}

json readJson(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in, nullptr, false);
}

/// The bundled MPC tuning without its wall-clock limit: a run's result then does not depend on how
/// loaded the machine is, and two runs of the same car can be compared exactly.
std::string deterministicMpc() {
  const std::string path = scratch() + "/study_cli_mpc_" + testName() + ".yaml";
  std::ifstream in(std::string(CODRIVE_SOURCE_DIR) + "/config/mpc.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string from = "time_limit_s: 0.006";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "config/mpc.yaml has no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), "time_limit_s: 1.0");
  std::ofstream(path) << text;
  return path;
}

/// study.json less what depends on the machine: wall and MPC step times.
json withoutTiming(json j) {
  j.erase("timing");
  for (json& r : j["runs"]) {
    r.erase("mpc_max_ms");
    r.erase("wall_time_s");
  }
  return j;
}

const std::string kTiny = " --runs 4 --laps 1 --stack full --seed 3";

TEST(StudyCli, ShardsMergeIntoTheUnshardedStudy) {
  const std::string mpc = " --mpc-config " + deterministicMpc();
  const std::string whole = dir("whole"), s1 = dir("s1"), s2 = dir("s2"), merged = dir("merged");
  Result r = codrive("study" + kTiny + mpc + " --jobs 2 --out " + whole);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("study: 4/4 run"), std::string::npos) << "a progress line per run:\n" << r.err;
  r = codrive("study" + kTiny + mpc + " --jobs 1 --shard 1/2 --out " + s1);
  ASSERT_EQ(r.status, 0) << r.err;
  r = codrive("study" + kTiny + mpc + " --jobs 1 --shard 2/2 --out " + s2);
  ASSERT_EQ(r.status, 0) << r.err;
  r = codrive("study merge " + s2 + " " + s1 + " --out " + merged);
  ASSERT_EQ(r.status, 0) << r.err;

  const json w = readJson(whole + "/study.json"), a = readJson(s1 + "/study.json"), m = readJson(merged + "/study.json");
  ASSERT_FALSE(w.is_discarded());
  ASSERT_FALSE(m.is_discarded());
  EXPECT_EQ(withoutTiming(m), withoutTiming(w));

  // the contract's fields
  ASSERT_EQ(w.at("runs").size(), 4u);
  for (const json& run : w.at("runs"))
    for (const char* key : {"id", "stack", "perturbation", "laps_completed", "left_track", "lap_times_s",
                            "best_lap_s", "max_excess_m", "emergency_activations", "mpc_max_ms", "mpc_failures",
                            "cones_hit", "off_courses", "best_scored_lap_s", "regen_energy_j",
                            "friction_brake_energy_j"})
      EXPECT_TRUE(run.contains(key)) << key;
  EXPECT_EQ(w.at("runs")[1].at("perturbation").size(), 30u);  // the plant's 26, the map's 4 (0 here)
  EXPECT_EQ(w.at("runs")[1].at("perturbation").at("map_missing_share_1"), 0.0);
  EXPECT_TRUE(w.at("runs")[1].at("perturbation").contains("sensor_unstamped_latency_s"));
  EXPECT_TRUE(w.at("settings").at("ranges").contains("sensor_unstamped_latency_s"));
  for (const char* key : {"completion_rate", "best_lap_mean_s", "best_lap_std_s", "tro_lap_time_s", "cones_hit",
                          "off_courses", "clean_runs", "best_scored_lap_mean_s"})
    EXPECT_TRUE(w.at("stacks").at("full").contains(key)) << key;
  for (const char* key : {"track", "laps", "runs", "seed", "ranges", "shard", "mode", "seed_purpose", "tuning_seeds"})
    EXPECT_TRUE(w.at("settings").contains(key)) << key;
  EXPECT_EQ(w.at("settings").at("mode"), "random");
  EXPECT_EQ(w.at("settings").at("seed_purpose"), "reporting");  // seed 3
  EXPECT_EQ(a.at("settings").at("shard").at("index"), 1);
  EXPECT_EQ(a.at("settings").at("shard").at("count"), 2);
  ASSERT_EQ(a.at("runs").size(), 2u);
  EXPECT_EQ(a.at("runs")[0].at("id"), 0);
  EXPECT_EQ(a.at("runs")[1].at("id"), 2);
  // run i is the same car in a smaller study (N does not enter the draw)
  const std::string two = dir("two");
  r = codrive("study --runs 1 --laps 1 --stack full --seed 3 --noise off --out " + two);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(readJson(two + "/study.json").at("runs")[0].at("perturbation"), w.at("runs")[0].at("perturbation"));
  EXPECT_EQ(readJson(two + "/study.json").at("runs")[0].at("noise_seed"), w.at("runs")[0].at("noise_seed"));
}

TEST(StudyCli, TheLadderPairsEveryStackWithTheBaselineAndAblatesTheAids) {
  const std::string out = dir("ladder");
  const Result r = codrive("study --runs 1 --laps 1 --stack baseline,paper,full --ablate --seed 3 --noise off "
                           "--mpc-config " + deterministicMpc() + " --jobs 2 --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ladder, paired against baseline"), std::string::npos) << r.out;
  const json s = readJson(out + "/study.json");
  const std::vector<std::string> stacks = {"baseline", "paper", "full", "full-grip_observer",
                                           "full-adaptive_delay_shift", "full-yaw_gain_schedule",
                                           "full-cautious_start"};
  EXPECT_EQ(s.at("settings").at("stacks").get<std::vector<std::string>>(), stacks);
  EXPECT_EQ(s.at("runs").size(), stacks.size()) << "one car, every stack";
  const json& specs = s.at("settings").at("stack_specs");
  EXPECT_EQ(specs.at("paper").at("llc"), "paper");
  EXPECT_FALSE(specs.at("paper").at("aids").at("grip_observer").get<bool>());
  EXPECT_TRUE(specs.at("full").at("aids").at("yaw_gain_schedule").get<bool>());
  EXPECT_FALSE(specs.at("full-yaw_gain_schedule").at("aids").at("yaw_gain_schedule").get<bool>());
  EXPECT_TRUE(specs.at("full-yaw_gain_schedule").at("aids").at("grip_observer").get<bool>());
  EXPECT_EQ(specs.at("baseline").at("llc"), "baseline");
  const json& ladder = s.at("ladder");
  EXPECT_EQ(ladder.at("reference"), "baseline");
  ASSERT_EQ(ladder.at("rungs").size(), stacks.size());
  for (std::size_t k = 0; k < stacks.size(); ++k) {
    const json& rung = ladder.at("rungs")[k];
    EXPECT_EQ(rung.at("stack"), stacks[k]);
    for (const char* key : {"runs", "completed_runs", "completion_rate", "best_lap_mean_s", "mean_lap_mean_s",
                            "tro_lap_time_s", "vs_reference", "vs_previous"})
      EXPECT_TRUE(rung.contains(key)) << stacks[k] << " " << key;
    if (k == 0) continue;
    EXPECT_EQ(rung.at("vs_reference").at("stack"), "baseline");
    EXPECT_EQ(rung.at("vs_reference").at("cars"), 1);
    EXPECT_EQ(rung.at("vs_previous").at("stack"), stacks[k - 1]);
  }
  // the paper's stack and the full one plan alike: one TRO line; the baseline's has no M_tv
  EXPECT_EQ(s.at("stacks").at("paper").at("tro_lap_time_s"), s.at("stacks").at("full").at("tro_lap_time_s"));
  EXPECT_GT(s.at("stacks").at("baseline").at("tro_lap_time_s").get<double>(),
            s.at("stacks").at("full").at("tro_lap_time_s").get<double>());
}

TEST(StudyCli, BadInputIsExit2) {
  EXPECT_EQ(codrive("study --help").status, 0);
  EXPECT_EQ(codrive("study merge --help").status, 0);
  const std::string out = " --out " + dir("out");
  EXPECT_EQ(codrive("study --laps 1" + out).status, 2) << "--runs is required";
  EXPECT_EQ(codrive("study --runs 1" + out).status, 2) << "--laps is required";
  EXPECT_EQ(codrive("study --runs 1 --laps 1 --stack other" + out).status, 2);
  EXPECT_EQ(codrive("study --runs 1 --laps 1 --stack full,,baseline" + out).status, 2);
  EXPECT_EQ(codrive("study --runs 1 --laps 1 --stack full,full" + out).status, 2);
  EXPECT_EQ(codrive("study --runs 1 --laps 1 --stack paper-grip_observer" + out).status, 2) << "paper has no aids";
  EXPECT_EQ(codrive("study --runs 1 --laps 1 --shard 3/2" + out).status, 2);
  EXPECT_EQ(codrive("study --runs 1 --laps 1 --shard x" + out).status, 2);
  // a bad study.yaml: its file and line
  const std::string bad = scratch() + "/study_cli_bad.yaml";
  std::ofstream(bad) << "perturbation:\n  mass_rel_1:\n    min: 0.1\n    max: 0.1\n  wings: 1\n";
  const Result r = codrive("study --runs 1 --laps 1 --config " + bad + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("codrive: error: " + bad + ":", 0), 0u) << r.err;
}

/// The bundled study.yaml with every range but `varying` held at its min.
std::string studyConfigVarying(const std::vector<std::string>& varying) {
  YAML::Node root = YAML::LoadFile(std::string(CODRIVE_SOURCE_DIR) + "/config/study.yaml");
  for (auto range : root["perturbation"])
    if (std::find(varying.begin(), varying.end(), range.first.as<std::string>()) == varying.end())
      range.second["max"] = range.second["min"].as<double>();
  YAML::Emitter out;
  out << root;
  const std::string path = scratch() + "/study_cli_config_" + testName() + ".yaml";
  std::ofstream(path) << out.c_str() << "\n";
  return path;
}

TEST(StudyCli, CornersModeSetsEachVaryingAxisAtItsEndsAndNamesTheRunsItNeeds) {
  // the bundled ranges: 26 axes vary, which needs 64 runs
  const std::string dir_corners = dir("corners"), out = " --out " + dir_corners;
  Result r = codrive("study --mode corners --runs 50 --laps 1" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("26 axes vary"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--runs 64"), std::string::npos) << r.err;
  EXPECT_EQ(codrive("study --mode corners --runs 96 --laps 1" + out).status, 2) << "not a power of two";
  EXPECT_EQ(codrive("study --mode sideways --runs 4 --laps 1" + out).status, 2);
  // two axes vary: 4 runs, a full factorial of mass and friction; on a tuning seed
  const std::string config = studyConfigVarying({"mass_rel_1", "peak_friction_rel_1"});
  r = codrive("study --mode corners --runs 4 --laps 1 --stack full --noise off --seed 1005 --jobs 2 --config " + config +
              " --mpc-config " + deterministicMpc() + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = readJson(dir_corners + "/study.json");
  ASSERT_FALSE(s.is_discarded());
  EXPECT_EQ(s.at("settings").at("mode"), "corners");
  EXPECT_EQ(s.at("settings").at("seed_purpose"), "tuning");
  ASSERT_EQ(s.at("runs").size(), 4u);
  const double corners[4][2] = {{-0.10, -0.35}, {0.10, -0.35}, {-0.10, 0.10}, {0.10, 0.10}};
  for (int i = 0; i < 4; ++i) {
    const json& p = s.at("runs")[i].at("perturbation");
    EXPECT_EQ(s.at("runs")[i].at("id"), i);
    EXPECT_DOUBLE_EQ(p.at("mass_rel_1").get<double>(), corners[i][0]) << i;
    EXPECT_DOUBLE_EQ(p.at("peak_friction_rel_1").get<double>(), corners[i][1]) << i;
    EXPECT_DOUBLE_EQ(p.at("tyre_b_rel_1").get<double>(), -0.15) << "held at its min";
    EXPECT_GT(s.at("runs")[i].at("regen_energy_j").get<double>(), 0.0);
  }
}

/// A shard as the study writes it, with a chosen seed and runs (no car needed).
std::string writeShard(const std::string& name, int k, int m, int seed, int runs = 2) {
  const std::string d = dir(name);
  std::filesystem::create_directories(d);
  json runs_json = json::array();
  for (int i = k - 1; i < runs; i += m)
    runs_json.push_back({{"id", i}, {"stack", "full"}, {"completed", true}, {"left_track", false},
                         {"best_lap_s", 20.0 + i}, {"mpc_max_ms", 1.0}, {"mpc_failures", 0}});
  json j = {{"settings",
             {{"track", "default_circuit"}, {"track_length_m", 100.0}, {"laps", 1}, {"runs", runs}, {"seed", seed},
              {"stacks", {"full"}}, {"noise", true}, {"ranges", {{"mass_rel_1", {{"min", -0.1}, {"max", 0.1}}}}},
              {"shard", {{"index", k}, {"count", m}}}}},
            {"runs", runs_json},
            {"stacks", {{"full", {{"tro_lap_time_s", 19.0}}}}},
            {"timing", {{"wall_time_s", 1.0}}}};
  std::ofstream(d + "/study.json") << j.dump(1);
  return d;
}

TEST(StudyCli, MergeOfMismatchedShardsIsExit2) {
  const std::string a = writeShard("a", 1, 2, 1), b = writeShard("b", 2, 2, 1);
  const std::string other_seed = writeShard("c", 2, 2, 5), other_runs = writeShard("d", 2, 2, 1, 3);
  const std::string out = " --out " + dir("merged");
  EXPECT_EQ(codrive("study merge " + a + " " + b + out).status, 0);
  for (const std::string& wrong : {other_seed, other_runs}) {
    const Result r = codrive("study merge " + a + " " + wrong + out);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("codrive: error: " + wrong + "/study.json: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("another study"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(codrive("study merge " + a + out).status, 2) << "shard 2 of 2 missing";
  EXPECT_EQ(codrive("study merge " + a + " " + a + out).status, 2) << "a shard twice";
  EXPECT_EQ(codrive("study merge " + dir("nothing") + out).status, 2) << "no study.json";
}

bool have(const std::string& tool) {
  const std::string cmd = "command -v " + tool + " >/dev/null 2>&1 || test -x /usr/sbin/" + tool;
  return std::system(cmd.c_str()) == 0;
}

TEST(StudySlurm, ScriptOnASingleNodeSlurmEqualsTheLocalStudy) {
  if (geteuid() != 0) GTEST_SKIP() << "SKIPPED: a local Slurm (munged, slurmctld, slurmd) needs root";
  for (const char* tool : {"munged", "slurmctld", "slurmd", "sbatch", "parallel"})
    if (!have(tool)) GTEST_SKIP() << "SKIPPED: " << tool << " not installed (scripts/install_deps.sh installs it)";
  const std::string src = CODRIVE_SOURCE_DIR;
  const std::string track = src + "/data/tracks/default_circuit.csv";
  const std::string mpc = deterministicMpc();
  const std::string local = dir("local"), cluster = dir("slurm"), par = dir("parallel");
  const std::string args = " --stack full --seed 11 --mpc-config " + mpc;
  Result r = codrive("study --track " + track + " --runs 2 --laps 1 --jobs 2" + args + " --out " + local);
  ASSERT_EQ(r.status, 0) << r.err;
  const json expected = withoutTiming(readJson(local + "/study.json"));

  // munged's socket is in here: a short name keeps its path below a socket's 108 characters
  const std::string slurm_dir = scratch() + "/slurm";
  std::filesystem::remove_all(slurm_dir);
  const std::string helper = src + "/tests/apps/slurm_local.sh";
  r = sh("bash " + helper + " start " + slurm_dir, 60);
  if (r.status == 0) {
    const std::string env = "env SLURM_CONF=" + slurm_dir + "/slurm.conf CODRIVE=" + std::string(CODRIVE_BINARY) + " ";
    r = sh(env + "bash " + src + "/scripts/slurm_study.sh " + track + " 2 1 2 " + cluster + args, 120);
    sh("bash " + helper + " stop " + slurm_dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(withoutTiming(readJson(cluster + "/study.json")), expected);
  } else {
    sh("bash " + helper + " stop " + slurm_dir);
    ADD_FAILURE() << "the single-node Slurm did not start:\n" << r.err;
  }

  r = sh("env CODRIVE=" + std::string(CODRIVE_BINARY) + " bash " + src + "/scripts/slurm_study.sh --launcher parallel " +
             track + " 2 1 2 " + par + args,
         120);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(withoutTiming(readJson(par + "/study.json")), expected);
}

TEST(StudyCli, TheStacksMapAsAMappingRunMakesItIsAStudyAxis) {
  // each run plans on its own map: the mapping errors, drawn per run (inside
  // perturbation:, whose last range precedes the top-level mpc_computation_delay)
  std::ifstream in(std::string(CODRIVE_SOURCE_DIR) + "/config/study.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml.insert(yaml.find("\nmpc_computation_delay:") + 1,
              "  map_noise_m: {min: 0.15, max: 0.15}\n  map_missing_share_1: {min: 0.15, max: 0.15}\n"
              "  map_duplicate_share_1: {min: 0.1, max: 0.1}\n  map_colour_errors: {min: 2, max: 2}\n");
  const std::string config = scratch() + "/study_cli_map_" + testName() + ".yaml";
  std::ofstream(config) << yaml;
  const std::string out = dir("map");
  const Result r = codrive("study --runs 2 --laps 2 --stack both --seed 5 --noise off --track fsg2019_cones --config " +
                           config + " --jobs 2 --out " + out);
  ASSERT_TRUE(r.status == 0 || r.status == 3) << r.err;
  const json s = readJson(out + "/study.json");
  ASSERT_FALSE(s.is_discarded());
  EXPECT_EQ(s.at("settings").at("ranges").at("map_colour_errors").at("max"), 2.0);
  ASSERT_EQ(s.at("runs").size(), 4u);
  for (const json& run : s.at("runs")) {
    ASSERT_TRUE(run.contains("map")) << run.dump();
    EXPECT_EQ(run.at("map").at("resided"), 2) << "the two colour errors";
    EXPECT_GT(run.at("map").at("gaps").get<int>(), 0) << "15 % of the cones missed";
    EXPECT_GE(run.at("cones_hit").get<int>(), 0);
  }
  for (const char* stack : {"full", "baseline"}) {
    const json& st = s.at("stacks").at(stack);
    EXPECT_EQ(st.at("runs"), 2);
    EXPECT_TRUE(st.contains("cones_hit") && st.contains("clean_runs") && st.contains("best_scored_lap_mean_s"));
  }
  EXPECT_EQ(s.at("settings").at("scoring").at("cone_down_or_out_s"), 2.0);
}

}  // namespace
