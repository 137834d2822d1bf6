#pragma once
// Helpers for the track tests: bundled track paths, the check that a track file is refused where
// it should be (their files go to a codrive::test::TempDir).
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "support/expect_input_error.hpp"
#include "support/temp_dir.hpp"
#include "track/reference_path.hpp"

namespace codrive::track::testing {

inline std::string bundledTrack(const std::string& file) {
  return std::string(CODRIVE_DATA_DIR) + "/data/tracks/" + file;
}

/// loadTrack refuses `path` with an InputError naming the file, `line` and `what`.
inline void expectInputError(const std::string& path, int line, const std::string& what) {
  codrive::test::expectInputError([](const std::string& p) { return loadTrack(p); }, path, line, what);
}

}  // namespace codrive::track::testing
