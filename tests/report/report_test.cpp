// The report's data side without a browser: the strict CSV reader (a truncated file is bad input
// naming its line), the thinning (spacing, averaging, caps), the page's data of synthetic runs
// written with the real writers, and the page itself (everything inline, the data intact).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "report/csv_table.hpp"
#include "report/downsample.hpp"
#include "report/html_report.hpp"
#include "report/report_data.hpp"
#include "support/temp_dir.hpp"
#include "synthetic_run.hpp"

namespace codrive::report {
namespace {

namespace fs = std::filesystem;

/// A fresh folder `name` in this process's own temporary directory.
std::string tempDir(const std::string& name) {
  static const test::TempDir scratch("report");
  const std::string dir = scratch.path(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string writeText(const std::string& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir + "/" + name, std::ios::binary) << text;
  return dir + "/" + name;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The InputError of f, or fails.
template <class F>
InputError inputError(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, "");
}

ReportAssets bundledAssets() { return {std::string(CODRIVE_DATA_DIR) + "/data/report", CODRIVE_CHARTJS}; }

TEST(ReportCsv, ReadsColumnsByNameAndKeepsNonFiniteValues) {
  const std::string dir = tempDir("csv");
  const CsvTable t = readCsvTable(writeText(dir, "a.csv", "t_s,tag,v\n0,a,1.5\n0.5,b,nan\r\n1,c,-inf\n"), {"t_s", "v"},
                                  {"tag"});
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_DOUBLE_EQ(t.column("t_s")[1], 0.5);
  EXPECT_DOUBLE_EQ(t.column("v")[0], 1.5);
  EXPECT_TRUE(std::isnan(t.column("v")[1]));  // a diverged run's log is still data
  EXPECT_TRUE(std::isinf(t.column("v")[2]));
  EXPECT_EQ(t.text("tag")[2], "c");
  EXPECT_EQ(inputError([&] { t.column("w"); }).line(), 1);
}

TEST(ReportCsv, TruncatedAndBrokenFilesNameTheirLine) {
  const std::string dir = tempDir("csv");
  // killed mid-write: the last row stops inside a cell
  InputError e = inputError([&] { readCsvTable(writeText(dir, "cut.csv", "a,b,c\n1,2,3\n4,5,6\n7,8"), {"a"}); });
  EXPECT_EQ(e.file(), dir + "/cut.csv");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.message().find("truncated"), std::string::npos) << e.message();
  // cut after a whole cell of the last column: only the missing line end tells
  e = inputError([&] { readCsvTable(writeText(dir, "end.csv", "a,b\n1,2\n3,4"), {"a"}); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.message().find("line end"), std::string::npos) << e.message();
  // a short row in the middle
  e = inputError([&] { readCsvTable(writeText(dir, "short.csv", "a,b\n1,2\n3\n5,6\n"), {"a"}); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.message().find("truncated row: 1 cells where the header has 2"), std::string::npos) << e.message();
  e = inputError([&] { readCsvTable(writeText(dir, "long.csv", "a,b\n1,2,3\n"), {"a"}); });
  EXPECT_EQ(e.line(), 2);
  e = inputError([&] { readCsvTable(writeText(dir, "text.csv", "a,b\n1,2\n3,x4\n"), {"a"}); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.message().find("column 'b'"), std::string::npos) << e.message();
  e = inputError([&] { readCsvTable(writeText(dir, "hdr.csv", "a,b\n1,2\n"), {"a", "t_s"}); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(e.message().find("'t_s'"), std::string::npos) << e.message();
  EXPECT_EQ(inputError([&] { readCsvTable(dir + "/missing.csv", {}); }).file(), dir + "/missing.csv");
  EXPECT_EQ(inputError([&] { readCsvTable(writeText(dir, "empty.csv", ""), {}); }).line(), 1);
}

TEST(ReportDownsample, DistanceStepsAveragesAndCaps) {
  std::vector<double> s, v;
  for (int i = 0; i <= 1000; ++i) s.push_back(0.01 * i), v.push_back(i % 2 ? 1.0 : -1.0);  // 0 .. 10 m
  const std::vector<std::size_t> rows = everyDistance(s, 0, s.size(), 1.0);
  ASSERT_EQ(rows.front(), 0u);
  ASSERT_EQ(rows.back(), 1000u);
  for (std::size_t k = 1; k + 1 < rows.size(); ++k) EXPECT_NEAR(s[rows[k]] - s[rows[k - 1]], 1.0, 0.0101);
  // an alternating signal picked at even rows aliases to -1; its mean over each metre is 0
  const nlohmann::json picked = pick(v, rows, 3), mean = pickMean(v, rows, s.size(), 3);
  for (std::size_t k = 0; k + 2 < rows.size(); ++k) {
    EXPECT_DOUBLE_EQ(picked[k].get<double>(), -1.0);
    EXPECT_NEAR(mean[k].get<double>(), 0.0, 1e-12);
  }
  EXPECT_EQ(everyNth(0, 100000, 10, 5000).size(), 5000u);
  EXPECT_EQ(everyNth(0, 1000, 10, 5000).size(), 100u);
  EXPECT_TRUE(pick({std::nan("")}, {0}, 2)[0].is_null());
  EXPECT_DOUBLE_EQ(rounded(12.3456, 2), 12.35);
}

TEST(ReportData, SimulateRunThinnedForThePage) {
  const std::string dir = tempDir("run");
  testing::SyntheticRun run;
  run.laps = 3;
  testing::writeSyntheticRun(dir, run);
  const nlohmann::json page = reportData(dir);
  EXPECT_EQ(page["kind"], "simulate");
  ASSERT_EQ(page["stacks"].size(), 1u);
  const nlohmann::json& st = page["stacks"][0];
  EXPECT_EQ(st["name"], "full");
  EXPECT_EQ(st["best_lap"], 2);  // the fastest flying lap, not lap 1 from standstill
  const double length_m = 2.0 * M_PI * run.radius_m;
  const double row_m = run.speed_mps * 0.005;  // the log's 200 Hz
  ASSERT_EQ(st["traces"].size(), 3u);
  for (const nlohmann::json& trace : st["traces"]) {
    const auto s = trace["s_m"].get<std::vector<double>>();
    // a sample each metre (the first row at least a metre on: 1 .. 1 + one row's 7.5 cm)
    for (std::size_t k = 1; k + 1 < s.size(); ++k) {
      EXPECT_GE(s[k] - s[k - 1], 1.0 - 0.051);
      EXPECT_LE(s[k] - s[k - 1], 1.0 + row_m + 0.051);
    }
    EXPECT_LT(s.front(), 0.2);
    EXPECT_GT(s.back(), length_m - 0.2);
    // the mean over each metre of the measured v = 15 + 0.5 sin(7 phi) stays within the signal's
    // range (the truth is 10 % faster)
    for (double v : trace["vx_mps"].get<std::vector<double>>()) EXPECT_NEAR(v, run.speed_mps, 0.51);
  }
  // the g-g cloud at 20 Hz: 3 laps of 25 s, the lateral acceleration v^2 / R
  const auto ay = st["gg"]["ay_mps2"].get<std::vector<double>>();
  EXPECT_NEAR(static_cast<double>(ay.size()), 3 * length_m / run.speed_mps * 20.0, 2.0);
  EXPECT_NEAR(ay[10], run.speed_mps * run.speed_mps / run.radius_m, 0.01);
  // the replay at 10 Hz
  EXPECT_NEAR(static_cast<double>(st["replay"]["t_s"].size()), 3 * length_m / run.speed_mps * 10.0, 2.0);
  // the line on the map: the best lap every half metre where the car truly was (5 cm outside
  // the circle the estimate says), drawn against the real edges
  const auto x = st["line"]["x_m"].get<std::vector<double>>(), y = st["line"]["y_m"].get<std::vector<double>>();
  EXPECT_EQ(st["line"]["lap"], 2);
  EXPECT_NEAR(static_cast<double>(x.size()), length_m / (std::ceil(0.5 / row_m) * row_m), 2.0);
  for (std::size_t i = 0; i < x.size(); i += 50)
    EXPECT_NEAR(std::hypot(x[i], y[i] - run.radius_m), run.radius_m + 0.05, 0.012);
  const auto rx = st["replay"]["x_m"].get<std::vector<double>>(), ry = st["replay"]["y_m"].get<std::vector<double>>();
  for (std::size_t i = 0; i < rx.size(); i += 50)
    EXPECT_NEAR(std::hypot(rx[i], ry[i] - run.radius_m), run.radius_m + 0.05, 0.012);
  // MPC steps: every 25 ms; 1 in 97 marked failed; 2 .. 8 ms, none over the 25 ms budget
  const nlohmann::json& mpc = st["mpc"];
  EXPECT_DOUBLE_EQ(mpc["period_ms"].get<double>(), 25.0);
  EXPECT_EQ(mpc["over_budget"], 0);
  EXPECT_EQ(mpc["failures"].get<int>(), (mpc["steps"].get<int>() + 96) / 97);
  int counted = 0;
  for (int c : mpc["histogram"]["counts"]) counted += c;
  EXPECT_EQ(counted, mpc["steps"].get<int>());
  const auto max_ms = mpc["max_ms"].get<std::vector<double>>();
  for (std::size_t k = 0; k + 1 < max_ms.size(); ++k) EXPECT_DOUBLE_EQ(max_ms[k], 8.0);  // the slowest of each 0.25 s
  // the plant's peak grip at 10 m/s, by hand: 190 kg, C_l 1.9032, D 1.6 at 600 N, -0.1 per load
  const double fz = (190.0 * 9.81 + 1.9032 * 100.0) / 4.0;
  EXPECT_NEAR(st["friction"]["a_mps2"][0].get<double>(), 4.0 * 1.6 * (1.0 - 0.1 * (fz - 600.0) / 600.0) * fz / 190.0,
              0.01);
  ASSERT_EQ(page["tro_lines"].size(), 1u);
  EXPECT_EQ(page["tro_lines"][0]["label"], "TRO");
  EXPECT_NEAR(page["track"]["length_m"].get<double>(), length_m, 1e-3);
}

TEST(ReportData, CompareHasTheLadderAndOneLinePerTuning) {
  const std::string dir = tempDir("compare");
  testing::writeSyntheticRun(dir + "/full", {"full", 2});
  testing::writeSyntheticRun(dir + "/paper", {"paper", 2});
  testing::writeSyntheticRun(dir + "/baseline", {"baseline", 2, 60.0, 14.0});
  writeText(dir, "compare.json", R"({"track": "synthetic_circle", "tro_lap_time_s": 24.0, "paper_tro_lap_time_s": 24.0})");
  const nlohmann::json page = reportData(dir);
  EXPECT_EQ(page["kind"], "compare");
  ASSERT_EQ(page["stacks"].size(), 3u);
  EXPECT_EQ(page["stacks"][0]["name"], "baseline");
  EXPECT_EQ(page["stacks"][1]["name"], "paper");
  EXPECT_EQ(page["stacks"][2]["name"], "full");
  // the paper's stack plans as the full stack does here: their TRO line is drawn once
  ASSERT_EQ(page["tro_lines"].size(), 2u);
  EXPECT_EQ(page["tro_lines"][0]["label"], "TRO without M_tv");
  EXPECT_EQ(page["tro_lines"][0]["stack"], "baseline");
  EXPECT_EQ(page["tro_lines"][1]["label"], "TRO");
  EXPECT_EQ(page["tro_lines"][1]["stack"], "full");
}

TEST(ReportData, TenLapComparePageStaysLight) {
  const std::string dir = tempDir("ten");
  testing::writeSyntheticRun(dir + "/full", {"full", 10});
  testing::writeSyntheticRun(dir + "/baseline", {"baseline", 10});
  writeText(dir, "compare.json", R"({"track": "synthetic_circle"})");
  const std::size_t log_bytes = fs::file_size(dir + "/full/log.csv");
  const std::size_t page_bytes = reportData(dir).dump().size();
  EXPECT_GT(log_bytes, 5'000'000u) << "50000 rows of 55 columns a stack";
  EXPECT_LT(page_bytes, 1'500'000u) << "the data of two 10-lap runs";
  fs::remove_all(dir);  // 35 MB of logs
}

TEST(ReportData, NoRunOrBadFilesAreBadInput) {
  const std::string dir = tempDir("empty");
  InputError e = inputError([&] { reportData(dir); });
  EXPECT_EQ(e.file(), dir);
  EXPECT_NE(e.message().find("no codrive run here"), std::string::npos) << e.message();
  EXPECT_EQ(inputError([&] { reportData(dir + "/absent"); }).file(), dir + "/absent");
  // a summary cut off while written: the line where it ends
  writeText(dir, "summary.json", "{\n  \"stack\": \"full\",\n  \"laps\": [\n    {\"lap\": 1,");
  e = inputError([&] { reportData(dir); });
  EXPECT_EQ(e.file(), dir + "/summary.json");
  EXPECT_EQ(e.line(), 4);
  writeText(dir, "summary.json", R"({"stack": "full", "laps": [{"lap": 1}]})");
  e = inputError([&] { reportData(dir); });
  EXPECT_NE(e.message().find("'time_s' of laps[0]"), std::string::npos) << e.message();
}

TEST(ReportPage, SelfContainedWithTheDataIntact) {
  const std::string dir = tempDir("page");
  testing::writeSyntheticRun(dir, {});
  // a name that would close the data's <script> element if written as it is
  std::string summary = readText(dir + "/summary.json");
  summary.replace(summary.find("synthetic_circle"), 16, "</script><b>x");
  writeText(dir, "summary.json", summary);
  const std::string path = writeReport(dir, bundledAssets());
  EXPECT_EQ(path, dir + "/report.html");
  const std::string html = readText(path);
  EXPECT_EQ(html.find("@CODRIVE_"), std::string::npos) << "a placeholder left";
  EXPECT_NE(html.find("Chart.js v3"), std::string::npos) << "the library inline";
  EXPECT_EQ(html.find("<script src"), std::string::npos) << "nothing loaded from elsewhere";
  EXPECT_EQ(html.find("<link"), std::string::npos);
  const std::string open = "<script type=\"application/json\" id=\"codrive-data\">";
  const std::size_t from = html.find(open) + open.size();
  const std::size_t to = html.find("</script>", from);
  ASSERT_NE(to, std::string::npos);
  const nlohmann::json data = nlohmann::json::parse(html.substr(from, to - from));
  EXPECT_EQ(data, reportData(dir));
  EXPECT_EQ(data["stacks"][0]["summary"]["track"], "</script><b>x");
  EXPECT_NE(html.find("<title>codrive report: Closed-loop run of the full stack on &lt;/script&gt;&lt;b&gt;x</title>"),
            std::string::npos);
}

TEST(ReportPage, MissingLibraryNamesThePackage) {
  const std::string dir = tempDir("nolib");
  testing::writeSyntheticRun(dir, {});
  ReportAssets assets = bundledAssets();
  assets.library_js = dir + "/nowhere/chart.min.js";
  const InputError e = inputError([&] { writeReport(dir, assets); });
  EXPECT_EQ(e.file(), assets.library_js);
  EXPECT_NE(e.message().find("libjs-chart.js"), std::string::npos) << e.message();
  EXPECT_FALSE(fs::exists(dir + "/report.html"));
}

}  // namespace
}  // namespace codrive::report
