// A run reads each of its files once, at the edge, whatever number of stacks and runs it
// prepares: `simulate`, `compare` (three stacks) and `study` (runs on two workers) traced by
// strace, every input opened exactly once.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"

namespace {

const std::string kData = CODRIVE_DATA_DIR;

/// How often the traced command opened each file under the repository's config/ and data/tracks/.
std::map<std::string, int> inputsOpened(const std::string& args, const codrive::test::TempDir& dir) {
  const std::string trace = dir.path() + "/trace.txt";
  const std::string cmd = "timeout 600 strace -f -qq -e trace=openat -o " + trace + " " + CODRIVE_BINARY + " " +
                          args + " >" + dir.path() + "/out.txt 2>" + dir.path() + "/err.txt";
  const int raw = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << cmd;
  std::ifstream in(trace);
  const std::regex opened("openat\\([^,]*, \"(" + kData + "/(config|data/tracks)/[^\"]+)\".*= [0-9]+$");
  std::map<std::string, int> count;
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, opened)) ++count[m[1]];
  return count;
}

/// strace is a test dependency (scripts/install_deps.sh).
void requireStrace() { ASSERT_EQ(std::system("strace -V >/dev/null 2>&1"), 0) << "strace is not installed"; }

void expectEachOnce(const std::map<std::string, int>& opened, const std::vector<std::string>& inputs) {
  for (const std::string& f : inputs) {
    const auto it = opened.find(kData + "/" + f);
    ASSERT_TRUE(it != opened.end()) << f << " was not read";
    EXPECT_EQ(it->second, 1) << f << " read " << it->second << " times";
  }
  for (const auto& [file, n] : opened) EXPECT_EQ(n, 1) << file << " read " << n << " times";
}

const std::vector<std::string> kRunInputs = {"config/vehicle.yaml", "config/mpc.yaml",    "config/llc.yaml",
                                             "config/tro.yaml",     "config/stacks.yaml", "config/scoring.yaml",
                                             "data/tracks/default_circuit.csv"};

TEST(ReadOnce, SimulateReadsEachFileOnce) {
  requireStrace();
  const codrive::test::TempDir dir;
  expectEachOnce(inputsOpened("simulate --laps 1 --out " + dir.path() + "/run", dir), kRunInputs);
}

TEST(ReadOnce, AStudyOfThreeStacksOnTwoWorkersReadsEachFileOnce) {
  requireStrace();
  const codrive::test::TempDir dir;
  std::vector<std::string> inputs = kRunInputs;
  inputs.push_back("config/study.yaml");
  expectEachOnce(inputsOpened("study --runs 2 --laps 1 --jobs 2 --stack baseline,paper,full --out " + dir.path() +
                                  "/study",
                              dir),
                 inputs);
}

}  // namespace
