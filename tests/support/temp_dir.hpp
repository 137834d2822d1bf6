#pragma once
// A test's own temporary directory: unique to the process and the name, created on
// construction, removed with everything in it on destruction.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace codrive::test {

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("codrive_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string path() const { return path_.string(); }
  /// The path of `file` in the directory.
  std::string operator/(const std::string& file) const { return (path_ / file).string(); }
  /// Writes `text` to `file` in the directory and returns its path.
  std::string write(const std::string& file, const std::string& text) const {
    const std::string p = *this / file;
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace codrive::test
