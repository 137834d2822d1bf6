#include "core/error.hpp"

#include <utility>

namespace codrive {

std::string formatLocation(const std::string& file, int line, const std::string& what) {
  if (file.empty()) return what;
  if (line > 0) return file + ":" + std::to_string(line) + ": " + what;
  return file + ": " + what;
}

InputError::InputError(std::string file, int line, const std::string& what)
    : std::runtime_error(formatLocation(file, line, what)),
      file_(std::move(file)),
      line_(line),
      message_(what) {}

SolverError::SolverError(std::string solver, std::string status, const std::string& what)
    : std::runtime_error(what), solver_(std::move(solver)), status_(std::move(status)) {}

}  // namespace codrive
