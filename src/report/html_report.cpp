#include "report/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "report/output_file.hpp"
#include "report/report_data.hpp"

namespace codrive::report {

namespace {

std::string readAsset(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Text placed inside a <script> element must not close it.
void checkInlineable(const std::string& text, const std::string& path) {
  std::string lower(text.size(), ' ');
  std::transform(text.begin(), text.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower.find("</script") != std::string::npos) throw InputError(path, 0, "contains '</script', cannot be inlined");
}

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// Replaces each mark of the template (there exactly once) by its text; the marks are found in
/// the template alone, never in the inserted texts.
std::string fill(const std::string& page, std::vector<std::pair<std::string, std::string>> parts,
                 const std::string& template_path) {
  std::vector<std::pair<std::size_t, std::size_t>> at;  // position in page, index in parts
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::size_t p = page.find(parts[i].first);
    if (p == std::string::npos || page.find(parts[i].first, p + 1) != std::string::npos)
      throw InputError(template_path, 0, "must hold the placeholder " + parts[i].first + " exactly once");
    at.emplace_back(p, i);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  std::size_t from = 0;
  for (const auto& [p, i] : at) {
    out.append(page, from, p - from);
    out += parts[i].second;
    from = p + parts[i].first.size();
  }
  out.append(page, from, std::string::npos);
  return out;
}

}  // namespace

std::string writeReport(const std::string& dir, const ReportAssets& assets) {
  nlohmann::json data;
  try {
    data = reportData(dir);
  } catch (const nlohmann::json::exception& e) {
    // a key of the wrong kind deep in a codrive file: still bad input, never a crash
    throw InputError(dir, 0, std::string("unexpected content in a codrive output: ") + e.what());
  }

  const std::string template_path = assets.template_dir + "/report.html";
  const std::string script_path = assets.template_dir + "/report.js";
  const std::string page = readAsset(template_path, "the report's page template");
  const std::string script = readAsset(script_path, "the report's figures script");
  std::ifstream probe(assets.library_js);
  if (!probe)
    throw InputError(assets.library_js, 0,
                     "Chart.js not found: install the Debian package libjs-chart.js (bash scripts/install_deps.sh) "
                     "or point CODRIVE_CHARTJS at chart.min.js");
  const std::string library = readAsset(assets.library_js, "Chart.js");
  checkInlineable(library, assets.library_js);
  checkInlineable(script, script_path);

  // JSON inside <script type="application/json">: "</" may not appear, "<\/" is the same string
  std::string blob = data.dump();
  for (std::size_t at = blob.find("</"); at != std::string::npos; at = blob.find("</", at + 3)) blob.replace(at, 2, "<\\/");

  const std::string html = fill(page,
                                {{"/*@CODRIVE_LIBRARY@*/", library},
                                 {"/*@CODRIVE_SCRIPT@*/", script},
                                 {"@CODRIVE_DATA@", blob},
                                 {"@CODRIVE_TITLE@", escapeHtml(data.value("title", std::string("codrive report")))}},
                                template_path);
  const std::string path = dir + "/report.html";
  openOutput(path) << html;
  return path;
}

}  // namespace codrive::report
