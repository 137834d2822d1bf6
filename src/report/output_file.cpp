#include "report/output_file.hpp"

#include <filesystem>
#include <limits>

#include "core/error.hpp"

namespace codrive::report {

void ensureDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) throw InputError(dir, 0, "cannot create output directory");
}

std::ofstream openOutput(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, "cannot write output file");
  out.precision(std::numeric_limits<double>::max_digits10 - 2);
  return out;
}

}  // namespace codrive::report
