#pragma once
// A test's own temporary directory. It lies under the build tree's test root
// (CODRIVE_TEST_TMP_ROOT, set by tests/CMakeLists.txt), not in the shared /tmp, where other
// checkouts test at the same time and leftovers pile up. Unique (mkdtemp), created on
// construction, removed with everything in it on destruction; with CODRIVE_KEEP_TEST_TMP set
// (to anything but empty) it is kept and its path printed, to look at what a test wrote.
#include <stdlib.h>  // mkdtemp

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace codrive::test {

class TempDir {
 public:
  /// `name` begins the directory's name, to tell whose it is; by default the running test's.
  explicit TempDir(const std::string& name = runningTest()) {
    const std::filesystem::path root = CODRIVE_TEST_TMP_ROOT;
    std::filesystem::create_directories(root);
    std::string pattern = (root / (name + "_XXXXXX")).string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    if (const char* keep = std::getenv("CODRIVE_KEEP_TEST_TMP"); keep && *keep) {
      std::cerr << "CODRIVE_KEEP_TEST_TMP: kept " << path_ << "\n";
      return;
    }
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// The directory.
  const std::string& path() const { return path_; }
  /// The path of `file` (or subdirectory) in the directory.
  std::string path(const std::string& file) const { return path_ + "/" + file; }
  /// Writes `text` to `file` in the directory, byte for byte, and returns its path.
  std::string write(const std::string& file, const std::string& text) const {
    const std::string p = path(file);
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  /// Suite and name of the running test as a file name; "codrive_test" outside a test.
  static std::string runningTest() {
    const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = t ? std::string(t->test_suite_name()) + "." + t->name() : "codrive_test";
    for (char& c : name)  // parameterised tests have '/' in their names
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
    return name;
  }

 private:
  std::string path_;
};

}  // namespace codrive::test
