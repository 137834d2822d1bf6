#pragma once
// Helpers for the track tests: files in a private temporary directory, bundled track paths, the
// check that a track file is refused where it should be.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "support/expect_input_error.hpp"
#include "track/reference_path.hpp"

namespace codrive::track::testing {

inline std::string bundledTrack(const std::string& file) {
  return std::string(CODRIVE_DATA_DIR) + "/data/tracks/" + file;
}

/// A fresh directory under the system temp dir, removed with the object.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "codrive_track_XXXXXX").string();
    if (!mkdtemp(pattern.data())) std::abort();
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// Writes `content` to a file of that name and returns its path.
  std::string write(const std::string& name, const std::string& content) const {
    const std::string p = path(name);
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// loadTrack refuses `path` with an InputError naming the file, `line` and `what`.
inline void expectInputError(const std::string& path, int line, const std::string& what) {
  codrive::test::expectInputError([](const std::string& p) { return loadTrack(p); }, path, line, what);
}

}  // namespace codrive::track::testing
