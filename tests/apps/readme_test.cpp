// The README's commands and names against the repository: the quick start's two commands are
// the scripts that install, build and run codrive (scripts/run.sh) or every test
// (scripts/test.sh, which CI runs as it is), every script a code block runs is there, and every
// repository path in backticks or a link exists (a layout table's names inside their row's
// folder). Only code blocks and backticks are read, so the prose may change freely.
#include <glob.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/markdown.hpp"

namespace {

namespace fs = std::filesystem;
using codrive::test::codeSpans;
using codrive::test::splitMarkdown;

const fs::path kRoot = CODRIVE_DATA_DIR;  // the source tree

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string word; in >> word;) w.push_back(word);
  return w;
}

/// The code-block lines that run a script, `bash SCRIPT [ARGUMENTS]`, as written.
std::vector<std::string> bashCommands(const std::string& readme) {
  std::vector<std::string> commands;
  for (const std::string& line : splitMarkdown(readme).code) {
    const std::string command = line.substr(std::min(line.size(), line.find_first_not_of(' ')));
    if (command.rfind("bash ", 0) == 0) commands.push_back(command);
  }
  return commands;
}

bool hasLine(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l == line) return true;
  return false;
}

/// Whether `path` (relative to the source tree, `*` allowed) names something there, or a module
/// of files (`src/planning/tro_accuracy`: its .hpp and .cpp). A placeholder folder or file
/// (TARGET, DIR: capitals only) stands for any, so the check stops before it.
bool existsInRepo(const std::string& path) {
  std::string prefix;
  for (std::istringstream parts(path); !parts.eof();) {
    std::string part;
    std::getline(parts, part, '/');
    if (!part.empty() && std::regex_match(part, std::regex("[A-Z0-9_]+"))) break;
    prefix += (prefix.empty() ? "" : "/") + part;
  }
  for (const std::string& pattern : {prefix, prefix + ".*"}) {
    glob_t found;
    const bool any = ::glob((kRoot / pattern).c_str(), 0, nullptr, &found) == 0;
    globfree(&found);
    if (any) return true;
  }
  return false;
}

/// The source tree's top folders: a word that starts with one of them is a repository path
/// (build trees and run outputs, `build*/` and `out/`, are not in the repository).
std::set<std::string> topFolders() {
  std::set<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(kRoot)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name.rfind("build", 0) != 0 && name != "out" && name != ".git") names.insert(name);
  }
  return names;
}

bool isRepoPath(const std::string& word, const std::set<std::string>& top) {
  const std::size_t slash = word.find('/');
  return slash != std::string::npos && top.count(word.substr(0, slash));
}

TEST(Readme, TheQuickStartIsTheScriptsThatRunAndTestAsCiDoes) {
  const std::string readme = readText(kRoot / "README.md");
  const std::vector<std::string> commands = bashCommands(readme);
  ASSERT_GE(commands.size(), 2u) << "the quick start's two commands, in code blocks";
  EXPECT_EQ(commands[0], "bash scripts/run.sh") << "the main job comes first";
  EXPECT_EQ(commands[1], "bash scripts/test.sh") << "then the tests";
  for (const std::string& command : {commands[0], commands[1]}) {
    const std::string script = readText(kRoot / words(command).at(1));
    EXPECT_NE(script.find("bash scripts/install_deps.sh"), std::string::npos) << command << " installs";
    EXPECT_NE(script.find("bash scripts/build.sh"), std::string::npos) << command << " builds";
  }
  EXPECT_NE(readText(kRoot / "scripts/run.sh").find("/codrive "), std::string::npos) << "the main job runs codrive";
  EXPECT_NE(readText(kRoot / "scripts/test.sh").find("ctest "), std::string::npos) << "the tests command runs ctest";
  EXPECT_TRUE(hasLine(readText(kRoot / ".ci/run"), commands[1])) << "CI runs the README's test command as it is";
}

TEST(Readme, EveryScriptACodeBlockRunsIsThere) {
  const std::vector<std::string> commands = bashCommands(readText(kRoot / "README.md"));
  ASSERT_FALSE(commands.empty());
  for (const std::string& command : commands) {
    const std::vector<std::string> w = words(command);
    ASSERT_GE(w.size(), 2u) << command;
    EXPECT_TRUE(fs::is_regular_file(kRoot / w[1])) << command;
  }
}

TEST(Readme, EveryRepositoryPathItNamesExists) {
  const std::string prose = splitMarkdown(readText(kRoot / "README.md")).prose;
  const std::set<std::string> top = topFolders();
  std::set<std::string> missing;
  int checked = 0;
  const auto check = [&](const std::string& path, bool exists) {
    ++checked;
    if (!exists) missing.insert(path);
  };
  for (const std::string& span : codeSpans(prose))
    for (const std::string& word : words(span))
      if (isRepoPath(word, top)) check(word, existsInRepo(word));
  // relative links: [text](docs/study.md), less the anchor
  const std::regex link(R"(\]\(([^)#:\s]+)(#[^)]*)?\))");
  for (std::sregex_iterator m(prose.begin(), prose.end(), link), end; m != end; ++m)
    check((*m)[1].str(), existsInRepo((*m)[1].str()));
  // a table row that starts with folders names what is in them: | `src/sim` | simulator (`car/`) |
  const std::regex name(R"([A-Za-z0-9_.*-]+(/[A-Za-z0-9_.*-]*)*)");
  const std::regex file_or_folder(R"(.*(/|\.[a-z]+))");
  for (std::istringstream lines(prose); !lines.eof();) {
    std::string row;
    std::getline(lines, row);
    if (row.rfind("|", 0) != 0) continue;
    const std::size_t cell_end = row.find('|', 1);
    std::vector<std::string> folders;
    for (const std::string& span : codeSpans(row.substr(0, cell_end)))
      if (isRepoPath(span + "/", top) && fs::is_directory(kRoot / span))
        folders.push_back(span.back() == '/' ? span.substr(0, span.size() - 1) : span);
    if (folders.empty() || cell_end == std::string::npos) continue;
    for (const std::string& span : codeSpans(row.substr(cell_end))) {
      if (isRepoPath(span, top) || !std::regex_match(span, name) || !std::regex_match(span, file_or_folder)) continue;
      bool found = false;
      for (const std::string& folder : folders) found = found || existsInRepo(folder + "/" + span);
      check(folders.front() + "/" + span, found);
    }
  }
  EXPECT_TRUE(missing.empty()) << "the README names what is not in the repository: " << ::testing::PrintToString(missing);
  EXPECT_GE(checked, 10) << "the README names the repository's folders (its layout)";
}

}  // namespace
