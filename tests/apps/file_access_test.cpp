// The library below apps/ computes; the edge reads. Only a few I/O files under src/ touch the file
// system (the YAML and text readers, the track and QP file formats, and the report layer, which
// writes a run's outputs and draws them), and every function that reads a file, directly or
// through another, is a reader by name (load..., read..., inspect...): a computing function such as
// prepareRace or runOnCar that opened a file would be named here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSrc = fs::path(CODRIVE_DATA_DIR) / "src";

/// Files whose job is a file format or the file system.
const std::set<std::string> kIoFiles = {
    "core/yaml_strict.cpp",  // YAML files, strictly
    "track/text_input.cpp",  // text files (tracks, logs)
    "track/centreline_csv.cpp",  // the centre-line CSV format, read and written
    "solver/qp/ocp_qp_io.cpp",  // QPs as text, for reproductions in tests and benchmarks
};

/// The report layer writes a run's outputs and draws a run directory: files are its job.
bool inReportLayer(const std::string& relative) { return relative.rfind("report/", 0) == 0; }

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every .cpp and .hpp under src/, by path relative to src/.
std::map<std::string, std::string> sources() {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(kSrc)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".cpp" || ext == ".hpp") out[fs::relative(entry.path(), kSrc).string()] = readText(entry.path());
  }
  return out;
}

/// The text without comments and string literals (a comment may name what it does not do).
std::string codeOnly(const std::string& text) {
  static const std::regex comment(R"(//[^\n]*|/\*[\s\S]*?\*/)");
  static const std::regex literal(R"("(?:[^"\\\n]|\\.)*")");
  return std::regex_replace(std::regex_replace(text, comment, ""), literal, "\"\"");
}

/// Top-level function definitions of a .cpp: name -> body (to the next definition), read line by
/// line: a definition starts at column 0 with a name and an opening parenthesis.
std::map<std::string, std::string> functions(const std::string& code) {
  static const std::regex head(R"(^[A-Za-z_][\w:<>,&*\s]*?\b(\w+)\s*\()");
  static const std::regex not_function(R"(^(namespace|struct|class|enum|using|template|typedef|static_assert)\b)");
  std::map<std::string, std::string> out;
  std::istringstream lines(code);
  std::string line, current;
  std::smatch m;
  while (std::getline(lines, line)) {
    if (std::regex_search(line, m, head) && !std::regex_search(line, not_function)) current = m[1];
    if (!current.empty()) out[current] += line + "\n";
  }
  return out;
}

TEST(FileAccess, OnlyTheIoFilesOutsideTheReportTouchTheFileSystem) {
  static const std::regex touch(R"(std::(i|o)?fstream|\bfopen\b|std::filesystem|\bgetenv\b|YAML::LoadFile)");
  int checked = 0;
  for (const auto& [file, text] : sources()) {
    if (kIoFiles.count(file) || inReportLayer(file)) continue;
    ++checked;
    std::smatch m;
    const std::string code = codeOnly(text);
    EXPECT_FALSE(std::regex_search(code, m, touch)) << "src/" << file << " uses " << m.str()
                                                    << ": reading and writing files is the edge's (apps/) or a reader's";
  }
  EXPECT_GT(checked, 100);  // the walk found the library
}

TEST(FileAccess, EveryFunctionThatReadsAFileIsAReader) {
  // the primitives, then every function that calls one or a reader found so far, to a fixpoint
  std::set<std::string> readers = {"loadYamlFile", "readTextFile", "readJsonFile", "readOcpQp"};
  std::map<std::string, std::string> bodies;  // "file: function" -> body
  for (const auto& [file, text] : sources()) {
    if (fs::path(file).extension() != ".cpp" || inReportLayer(file)) continue;
    for (const auto& [name, body] : functions(codeOnly(text))) bodies[file + ": " + name] = body;
  }
  std::map<std::string, std::string> reads;  // reader -> where it was found to read
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [where, body] : bodies) {
      const std::string name = where.substr(where.find(": ") + 2);
      if (readers.count(name)) continue;
      for (const std::string& r : readers)
        if (std::regex_search(body, std::regex("\\b" + r + "\\s*\\("))) {
          readers.insert(name);
          reads[name] = where + " calls " + r;
          grew = true;
          break;
        }
    }
  }
  static const std::regex reader_name("^(load|read|inspect)[A-Z]\\w*$");
  for (const auto& [name, why] : reads)
    EXPECT_TRUE(std::regex_match(name, reader_name)) << why << ": a function that reads a file is a reader, "
                                                     << "called from apps/ with its result handed down";
  EXPECT_TRUE(readers.count("loadVehicleParams") && readers.count("readTrackFile")) << "the scan finds the readers";
  for (const char* computing : {"prepareRace", "runOnCar", "runOnModel", "runStudy", "worldOf", "identifyPlanningModel"})
    EXPECT_FALSE(readers.count(computing)) << computing << " reads a file";
}

}  // namespace
