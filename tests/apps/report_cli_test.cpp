// `codrive report DIR` on bad input: a directory without a run, a truncated log or summary, a
// missing plotting library. Exit status 2 and one line naming the file, the line and the problem;
// never a crash, never a page drawn from half a file. The runs are synthetic (written with the
// real writers) so each case takes a second.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"
#include "synthetic_run.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string err;
};

/// This process's own temporary directory.
const codrive::test::TempDir& scratch() {
  static const codrive::test::TempDir dir("report_cli");
  return dir;
}

Result report(const std::string& dir, const std::string& env = "") {
  const std::string err_file = scratch().path("report_err.txt");
  const std::string cmd =
      env + " timeout 120 " + std::string(CODRIVE_BINARY) + " report '" + dir + "' >/dev/null 2>" + err_file;
  const int raw = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

std::string freshDir(const std::string& name) {
  const std::string dir = scratch().path(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Exit 2 with one line `codrive: error: FILE[:LINE]: ...` holding every expected piece.
void expectBadInput(const Result& r, const std::vector<std::string>& pieces) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("codrive: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const std::string& p : pieces) EXPECT_NE(r.err.find(p), std::string::npos) << "no '" << p << "' in " << r.err;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ReportCli, DirectoryWithoutARun) {
  const std::string dir = freshDir("empty");
  expectBadInput(report(dir), {dir + ": ", "no codrive run here"});
  expectBadInput(report(dir + "/absent"), {dir + "/absent: ", "not a directory"});
  std::ofstream(dir + "/notes.txt") << "not a run\n";
  expectBadInput(report(dir + "/notes.txt"), {"notes.txt: ", "not a directory"});
  EXPECT_FALSE(fs::exists(dir + "/report.html"));
}

TEST(ReportCli, TruncatedLogNamesFileAndLine) {
  const std::string dir = freshDir("truncated_log");
  codrive::testing::writeSyntheticRun(dir, {});
  ASSERT_EQ(report(dir).status, 0) << "the whole run draws";
  const std::string log = readText(dir + "/log.csv");
  const long lines = std::count(log.begin(), log.end(), '\n');
  // killed while writing: the file stops in the middle of a row
  const std::size_t cut = log.rfind('\n', log.size() - 2) + 40;
  std::ofstream(dir + "/log.csv", std::ios::binary) << log.substr(0, cut);
  fs::remove(dir + "/report.html");
  expectBadInput(report(dir), {dir + "/log.csv:" + std::to_string(lines) + ": ", "truncated"});
  EXPECT_FALSE(fs::exists(dir + "/report.html")) << "no page from half a log";
  // a row short of cells in the middle
  std::string shortened = log;
  const std::size_t line4 = shortened.find('\n', shortened.find('\n', shortened.find('\n') + 1) + 1) + 1;
  shortened.erase(shortened.find(",", line4), shortened.find("\n", line4) - shortened.find(",", line4));
  std::ofstream(dir + "/log.csv", std::ios::binary) << shortened;
  const std::string header = log.substr(0, log.find('\n'));
  const long columns = std::count(header.begin(), header.end(), ',') + 1;
  expectBadInput(report(dir), {dir + "/log.csv:4: ",
                               "truncated row: 1 cells where the header has " + std::to_string(columns)});
}

TEST(ReportCli, TruncatedSummaryAndMpcStepsNameTheirFile) {
  const std::string dir = freshDir("truncated_summary");
  codrive::testing::writeSyntheticRun(dir, {});
  const std::string summary = readText(dir + "/summary.json");
  std::ofstream(dir + "/summary.json", std::ios::binary) << summary.substr(0, summary.size() / 2);
  expectBadInput(report(dir), {dir + "/summary.json:", "truncated JSON"});
  std::ofstream(dir + "/summary.json", std::ios::binary) << summary;
  const std::string steps = readText(dir + "/mpc_steps.csv");
  std::ofstream(dir + "/mpc_steps.csv", std::ios::binary) << steps.substr(0, steps.size() - 3);
  expectBadInput(report(dir), {dir + "/mpc_steps.csv:", "truncated"});
}

TEST(ReportCli, MissingChartJsSaysHowToInstallIt) {
  const std::string dir = freshDir("no_library");
  codrive::testing::writeSyntheticRun(dir, {});
  expectBadInput(report(dir, "CODRIVE_CHARTJS=" + dir + "/none.js"), {dir + "/none.js: ", "libjs-chart.js",
                                                                      "scripts/install_deps.sh"});
}

}  // namespace
