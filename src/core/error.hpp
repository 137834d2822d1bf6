#pragma once
// Errors raised for bad user input (files, options). The command line turns an InputError into
// `codrive: error: FILE:LINE: what` and exit status 2.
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

/// Formats "FILE:LINE: what", "FILE: what" or "what".
std::string formatLocation(const std::string& file, int line, const std::string& what);

}  // namespace codrive
