#pragma once
// Output files: created with their directory, failures reported as errors that name the file.
#include <fstream>
#include <string>

namespace codrive::report {

/// Creates `dir` (and parents) if needed; throws InputError naming it when that fails.
void ensureDirectory(const std::string& dir);
/// Opens `path` for writing with full double precision; throws InputError when it cannot.
std::ofstream openOutput(const std::string& path);

}  // namespace codrive::report
