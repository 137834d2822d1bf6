#include "report/html_report.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "report/output_file.hpp"
#include "report/svg_plot.hpp"

namespace codrive::report {

namespace {

namespace fs = std::filesystem;

/// Columns of a comma-separated file with a header line, by name.
std::map<std::string, std::vector<double>> readColumns(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<double>> cols;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    std::stringstream ls(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(ls, cell, ','); ++i) {
      try {
        cols[names[i]].push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw InputError(path, row, "not a number in column '" + names[i] + "': '" + cell + "'");
      }
    }
  }
  return cols;
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(path, 0, std::string("not a codrive JSON file: ") + e.what());
  }
}

/// Samples of one lap of a log (the best flying lap, else the last one).
Series lapSeries(const std::map<std::string, std::vector<double>>& log, int lap, const std::string& xcol,
                 const std::string& ycol, const std::string& label, const std::string& colour) {
  Series s{label, colour, {}, {}, false};
  const auto& laps = log.at("lap");
  for (std::size_t i = 0; i < laps.size(); ++i)
    if (static_cast<int>(laps[i]) == lap) s.x.push_back(log.at(xcol)[i]), s.y.push_back(log.at(ycol)[i]);
  return s;
}

int bestLap(const nlohmann::json& summary) {
  int best = 1;
  double t = 1e18;
  for (const auto& l : summary["laps"])
    if (l["lap"].get<int>() >= 2 && l["time_s"].get<double>() < t) t = l["time_s"], best = l["lap"];
  return best;
}

struct Run {
  std::string name, colour;
  nlohmann::json summary;
  std::map<std::string, std::vector<double>> log;
};

}  // namespace

std::string writeReport(const std::string& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir, 0, "not a directory of codrive outputs");
  std::vector<Run> runs;
  std::map<std::string, std::vector<double>> tro;
  const bool compare = fs::exists(dir + "/compare.json");
  const std::string tro_csv = compare ? dir + "/tro/raceline.csv" : dir + "/raceline.csv";
  if (fs::exists(tro_csv)) tro = readColumns(tro_csv);
  for (const auto& [sub, colour] : std::vector<std::pair<std::string, std::string>>{{"full", "#d62728"}, {"baseline", "#1f77b4"}, {"", "#d62728"}}) {
    const std::string d = sub.empty() ? dir : dir + "/" + sub;
    if ((sub.empty() && compare) || !fs::exists(d + "/summary.json")) continue;
    Run r;
    r.summary = readJson(d + "/summary.json");
    r.name = r.summary.value("stack", sub.empty() ? "run" : sub);
    r.colour = colour;
    if (fs::exists(d + "/log.csv")) r.log = readColumns(d + "/log.csv");
    runs.push_back(std::move(r));
  }
  if (runs.empty() && tro.empty()) throw InputError(dir, 0, "holds neither summary.json nor raceline.csv");

  std::vector<std::pair<std::string, Chart>> figs;
  Chart speed{"Longitudinal velocity along the track (best flying lap)", "s [m]", "v_x [m/s]", {}, false};
  if (!tro.empty()) speed.series.push_back({"TRO", "#2ca02c", tro["s_m"], tro["vx_mps"], false});
  for (const Run& r : runs)
    if (!r.log.empty()) speed.series.push_back(lapSeries(r.log, bestLap(r.summary), "s_m", "vx_mps", r.name, r.colour));
  figs.push_back({"fig_speed.svg", speed});

  Chart path{"Driven line (best flying lap)", "x [m]", "y [m]", {}, true, 720, 540};
  if (!tro.empty()) path.series.push_back({"TRO", "#2ca02c", tro["x_m"], tro["y_m"], false});
  for (const Run& r : runs)
    if (!r.log.empty()) path.series.push_back(lapSeries(r.log, bestLap(r.summary), "x_m", "y_m", r.name, r.colour));
  figs.push_back({"fig_path.svg", path});

  Chart gg{"Accelerations (g-g diagram)", "a_y [m/s^2]", "a_x [m/s^2]", {}, true, 540, 480};
  for (const Run& r : runs)
    if (!r.log.empty()) gg.series.push_back({r.name, r.colour, r.log.at("ay_mps2"), r.log.at("ax_mps2"), true});
  figs.push_back({"fig_gg.svg", gg});

  Chart laps{"Lap times", "lap", "time [s]", {}, false};
  for (const Run& r : runs) {
    Series s{r.name, r.colour, {}, {}, true};
    for (const auto& l : r.summary["laps"]) s.x.push_back(l["lap"].get<double>()), s.y.push_back(l["time_s"].get<double>());
    laps.series.push_back(s);
  }
  figs.push_back({"fig_laps.svg", laps});

  std::ostringstream html;
  html << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>codrive report</title></head><body "
          "style='font-family:sans-serif'>\n<h1>codrive report</h1>\n<table border='1' cellpadding='4' "
          "style='border-collapse:collapse'><tr><th></th><th>best lap [s]</th><th>mean lap [s]</th><th>left track</th>"
          "<th>MPC median / max [ms]</th></tr>\n";
  if (!runs.empty()) html << "<tr><td>TRO</td><td>" << runs.front().summary.value("tro_lap_time_s", 0.0) << "</td><td></td><td></td><td></td></tr>\n";
  for (const Run& r : runs)
    html << "<tr><td>" << r.name << "</td><td>" << r.summary.value("best_lap_s", 0.0) << "</td><td>"
         << r.summary.value("mean_lap_s", 0.0) << "</td><td>" << (r.summary.value("left_track", false) ? "yes" : "no")
         << "</td><td>" << r.summary["mpc"].value("median_ms", 0.0) << " / " << r.summary["mpc"].value("max_ms", 0.0)
         << "</td></tr>\n";
  html << "</table>\n";
  for (const auto& [file, chart] : figs) {
    if (chart.series.empty()) continue;
    const std::string svg = renderSvg(chart);
    openOutput(dir + "/" + file) << svg;
    html << "<p>" << svg << "</p>\n";
  }
  html << "</body></html>\n";
  openOutput(dir + "/report.html") << html.str();
  return dir + "/report.html";
}

}  // namespace codrive::report
