#pragma once
// Errors raised for bad user input (files, options) and for a solver that found no solution.
// The command line turns an InputError into `codrive: error: FILE:LINE: what` and exit status 2,
// any other error (a SolverError among them) into exit status 3.
#include <stdexcept>
#include <string>

namespace codrive {

class InputError : public std::runtime_error {
 public:
  /// @param file  the offending file ("" when the input is not a file, e.g. an option)
  /// @param line  1-based line number, 0 when no single line is at fault
  InputError(std::string file, int line, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

/// A solver that did not converge where a solution is needed (e.g. the TRO a closed-loop run
/// tracks): which solver it was and the status it reported.
class SolverError : public std::runtime_error {
 public:
  SolverError(std::string solver, std::string status, const std::string& what);
  const std::string& solver() const { return solver_; }
  const std::string& status() const { return status_; }

 private:
  std::string solver_;
  std::string status_;
};

/// Formats "FILE:LINE: what", "FILE: what" or "what".
std::string formatLocation(const std::string& file, int line, const std::string& what);

}  // namespace codrive
