// The report as a person sees it: the page of a short `compare` run and of a small `study`,
// opened in headless Chromium (Debian's chromium, installed by scripts/install_deps.sh). The page's
// self-check (report.html?selftest) counts the coloured pixels each chart drew in its plot area,
// plays the replay for a second and lists every error the page raised; the test reads it from
// the DOM Chromium dumps, and takes a screenshot beside the report (report.png; the test's
// directory, removed at its end, is kept with CODRIVE_KEEP_TEST_TMP=1).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out, err;
};

/// A path in this process's own temporary directory.
std::string scratch(const std::string& name) {
  static const codrive::test::TempDir dir("report_browser");
  return dir.path(name);
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Result shell(const std::string& cmd, const std::string& tag, int timeout_s) {
  const std::string base = scratch(tag);
  const int raw = std::system(("timeout " + std::to_string(timeout_s) + " " + cmd + " >" + base + ".out 2>" + base +
                               ".err </dev/null").c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readText(base + ".out");
  r.err = readText(base + ".err");
  return r;
}

/// chromium on PATH, "" when there is none.
std::string chromium() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && fs::exists(d + "/chromium")) return d + "/chromium";
  return "";
}

/// Headless Chromium on a file, root's sandbox off, with its own profile (tests run in parallel)
/// that is also its home (crash reports, dconf: not in ~). Its temporary files (the singleton's
/// socket, shared memory) go to the test root, not /tmp: not to the profile, as a socket's path
/// must stay below 108 characters, and Chromium aborts when the profile's would be longer.
std::string chromiumCommand(const std::string& profile) {
  fs::create_directories(profile);
  return "env HOME=" + profile + " TMPDIR=" CODRIVE_TEST_TMP_ROOT " " + chromium() +
         " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --hide-scrollbars --no-first-run"
         " --user-data-dir=" + profile + " --enable-logging=stderr --v=0 --virtual-time-budget=15000";
}

/// The bundled MPC tuning without its wall-clock limit: what the runs drive does not depend on
/// how loaded the machine is (a step cut short at launch can end a run in a safe stop).
std::string deterministicMpc(const std::string& tag) {
  std::string text = readText(std::string(CODRIVE_DATA_DIR) + "/config/mpc.yaml");
  const std::string from = "time_limit_s: 0.006";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "config/mpc.yaml has no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), "time_limit_s: 1.0");
  const std::string path = scratch("mpc_" + tag + ".yaml");
  std::ofstream(path) << text;
  return path;
}

struct PageCheck {
  nlohmann::json self;        ///< the page's self-check
  std::string console;        ///< Chromium's log of the page's console
};

/// Opens the report with ?selftest and reads the page's verdict from the dumped DOM.
PageCheck openInChromium(const std::string& html, const std::string& tag) {
  const std::string profile = scratch("profile_" + tag);
  fs::remove_all(profile);
  const Result r = shell(chromiumCommand(profile) + " --dump-dom 'file://" + html + "?selftest'", tag + "_dom", 180);
  fs::remove_all(profile);
  EXPECT_EQ(r.status, 0) << r.err;
  PageCheck c;
  for (std::istringstream lines(r.err); !lines.eof();) {
    std::string line;
    std::getline(lines, line);
    if (line.find("CONSOLE") != std::string::npos) c.console += line + "\n";
  }
  const std::size_t tag_at = r.out.find("id=\"codrive-selftest\"");
  if (tag_at == std::string::npos) {
    ADD_FAILURE() << "the page wrote no self-check (its script did not run to the end)\n" << c.console;
    return c;
  }
  const std::size_t from = r.out.find('>', tag_at) + 1;
  std::string text = r.out.substr(from, r.out.find("</pre>", from) - from);
  for (const auto& [entity, ch] : {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}})
    for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at + 1))
      text.replace(at, entity.size(), ch);
  c.self = nlohmann::json::parse(text, nullptr, false);
  EXPECT_FALSE(c.self.is_discarded()) << text;
  return c;
}

void expectNoErrors(const PageCheck& c) {
  EXPECT_TRUE(c.self.contains("errors") && c.self["errors"].empty()) << c.self["errors"].dump(2);
  for (const char* bad : {"Uncaught", "Error", "error"}) EXPECT_EQ(c.console.find(bad), std::string::npos) << c.console;
}

/// Every listed figure is on the page and drew data (coloured pixels, not only axes and grid).
void expectFigures(const PageCheck& c, const std::set<std::string>& ids, int min_px = 300) {
  std::set<std::string> seen;
  for (const nlohmann::json& f : c.self.value("figures", nlohmann::json::array())) {
    const std::string id = f.value("id", "");
    if (!ids.count(id)) continue;
    seen.insert(id);
    EXPECT_GT(f.value("points", 0), 0) << id;
    EXPECT_GT(f.value("coloured_px", 0), min_px) << id << " is blank";
  }
  for (const std::string& id : ids) EXPECT_TRUE(seen.count(id)) << "figure " << id << " missing";
}

/// report.png beside the report: the whole page, the replay at t_s.
void screenshot(const std::string& dir, const std::string& tag, double t_s) {
  const std::string profile = scratch("profile_" + tag + "_png");
  fs::remove_all(profile);
  const std::string png = dir + "/report.png";
  fs::remove(png);
  const Result r = shell(chromiumCommand(profile) + " --window-size=1400,7400 --screenshot=" + png + " 'file://" + dir +
                             "/report.html?t=" + std::to_string(t_s) + "'",
                         tag + "_png", 180);
  fs::remove_all(profile);
  EXPECT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 100'000u) << "a page of figures, not a blank one";
  EXPECT_EQ(readText(png).substr(1, 3), "PNG");
  std::cout << "screenshot: " << png << "\n";
}

TEST(ReportBrowser, CompareReportRendersEveryFigureAndTheReplay) {
  ASSERT_FALSE(chromium().empty()) << "chromium not found: bash scripts/install_deps.sh installs it";
  const std::string dir = scratch("compare");
  fs::remove_all(dir);
  // compare writes the report itself; 3 = a stack did not complete, its outputs and the page stand
  const Result run = shell(std::string(CODRIVE_BINARY) + " compare --laps 2 --mpc-config " + deterministicMpc("compare") +
                               " --out " + dir, "compare", 900);
  ASSERT_TRUE(run.status == 0 || run.status == 3) << run.err;
  ASSERT_TRUE(fs::exists(dir + "/report.html")) << run.err;
  const std::string html = readText(dir + "/report.html");
  EXPECT_EQ(html.find("<script src"), std::string::npos) << "opens offline: nothing loaded from elsewhere";
  EXPECT_LT(html.size(), 2'000'000u) << "a light page";

  const PageCheck c = openInChromium(dir + "/report.html", "compare");
  EXPECT_EQ(c.self.value("kind", ""), "compare");
  expectNoErrors(c);
  expectFigures(c, {"fig-speed", "fig-map-0", "fig-map-1", "fig-map-2", "fig-map-3", "fig-dynamics-vx_mps",
                    "fig-dynamics-delta_deg", "fig-dynamics-mtv_nm", "fig-dynamics-torque_nm", "fig-gg",
                    "fig-laps-per-lap", "fig-laps-spread", "fig-mpc-trace", "fig-mpc-histogram"});
  // the replay: at t = 0 the cars on the start line and the TRO line; played, time went on and
  // the first car moved; at 10 s both cars with the last 3 s of their path
  expectFigures(c, {"fig-replay"}, 150);
  ASSERT_TRUE(c.self.contains("replay") && c.self["replay"].is_object()) << c.self.dump();
  const nlohmann::json& replay = c.self["replay"];
  EXPECT_GT(replay.value("t_s", 0.0), 0.5);
  EXPECT_GT(replay.value("moved_m", 0.0), 0.2);
  EXPECT_GT(replay.value("seek_t_s", 0.0), 5.0);
  EXPECT_GT(replay.value("coloured_px", 0), 600) << replay.dump();
  screenshot(dir, "compare", 20.0);
}

TEST(ReportBrowser, StudyReportRendersCompletionAndSpread) {
  ASSERT_FALSE(chromium().empty()) << "chromium not found: bash scripts/install_deps.sh installs it";
  const std::string dir = scratch("study");
  fs::remove_all(dir);
  const Result run = shell(std::string(CODRIVE_BINARY) + " study --runs 2 --laps 1 --jobs 2 --mpc-config " +
                               deterministicMpc("study") + " --out " + dir, "study", 900);
  ASSERT_EQ(run.status, 0) << run.err;
  const Result page = shell(std::string(CODRIVE_BINARY) + " report " + dir, "study_report", 120);
  ASSERT_EQ(page.status, 0) << page.err;
  const PageCheck c = openInChromium(dir + "/report.html", "study");
  EXPECT_EQ(c.self.value("kind", ""), "study");
  expectNoErrors(c);
  // the spread draws the TRO marks whatever the runs did; the bars need a completed run
  const nlohmann::json study = nlohmann::json::parse(readText(dir + "/study.json"));
  bool any_completed = false;
  for (const auto& [name, s] : study["stacks"].items()) any_completed = any_completed || s["completed_runs"] > 0;
  expectFigures(c, any_completed ? std::set<std::string>{"fig-study-completion", "fig-study-spread"}
                                 : std::set<std::string>{"fig-study-spread"});
  screenshot(dir, "study", 0.0);
}

}  // namespace
