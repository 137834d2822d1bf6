// `codrive report` of a compare directory: reading the logs, thinning them and writing the page,
// for runs of 2 and 10 laps (goal: a 10-lap compare, two 50 000-row logs, in well under 5 s).
// The runs are synthetic laps of a 377 m circle at 15 m/s, written with the real writers.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "report/html_report.hpp"
#include "synthetic_run.hpp"

namespace {

std::string compareDir(int laps) {
  const std::string dir = std::filesystem::temp_directory_path().string() + "/codrive_bench_report_" +
                          std::to_string(laps);
  codrive::testing::writeSyntheticRun(dir + "/full", {"full", laps});
  codrive::testing::writeSyntheticRun(dir + "/baseline", {"baseline", laps, 60.0, 14.0});
  std::ofstream(dir + "/compare.json") << R"({"track": "synthetic_circle"})" << '\n';
  return dir;
}

void BM_ReportOfCompare(benchmark::State& state) {
  const int laps = static_cast<int>(state.range(0));
  const std::string dir = compareDir(laps);
  const codrive::report::ReportAssets assets{std::string(CODRIVE_DATA_DIR) + "/data/report", CODRIVE_CHARTJS};
  for (auto _ : state) benchmark::DoNotOptimize(codrive::report::writeReport(dir, assets));
  state.counters["page_MB"] = std::filesystem::file_size(dir + "/report.html") / 1e6;
  state.counters["logs_MB"] =
      (std::filesystem::file_size(dir + "/full/log.csv") + std::filesystem::file_size(dir + "/baseline/log.csv")) / 1e6;
}
BENCHMARK(BM_ReportOfCompare)->Arg(2)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
