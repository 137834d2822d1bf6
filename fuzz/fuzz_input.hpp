#pragma once
// Shared by the fuzz targets: the readers take paths, so each input goes through a real file,
// and the one outcome besides success that counts as correct is an InputError naming that
// file with a line inside it. Anything else (another exception, a crash, a sanitizer report,
// a hang, a memory blow-up) is left to libFuzzer to report.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace codrive::fuzz {

/// Writes the input to a file in a per-process temporary directory (removed at exit) and
/// returns its path; the file name matters to the readers only through its stem.
inline std::string writeInput(const uint8_t* data, size_t size, const std::string& name) {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "codrive_fuzz_XXXXXX").string();
    if (!mkdtemp(pattern.data())) std::abort();
    static std::filesystem::path keep(pattern);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(keep, ec);
    });
    return keep;
  }();
  const std::string path = (dir / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();
  return path;
}

/// An expected rejection must say which file and, when it names a line, one that exists.
inline void checkRejection(const InputError& e, const std::string& path, const uint8_t* data, size_t size) {
  const long lines = 1 + std::count(data, data + size, static_cast<uint8_t>('\n'));
  if (e.file() != path || e.line() < 0 || e.line() > lines || e.message().empty()) {
    std::fprintf(stderr, "badly located InputError: file '%s' (expected '%s'), line %d of %ld: %s\n",
                 e.file().c_str(), path.c_str(), e.line(), lines, e.what());
    std::abort();
  }
}

}  // namespace codrive::fuzz

/// Runs `body(path)` on the input written to a file called `name`; InputError is accepted when
/// well located, every other exception escapes (libFuzzer reports it as a crash).
#define CODRIVE_FUZZ_FILE(name, body)                                            \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {      \
    const std::string path = codrive::fuzz::writeInput(data, size, name);        \
    try {                                                                        \
      body(path);                                                                \
    } catch (const codrive::InputError& e) {                                     \
      codrive::fuzz::checkRejection(e, path, data, size);                        \
    }                                                                            \
    return 0;                                                                    \
  }
