#pragma once
// The program's version: the project version from CMake and, when the sources were a git
// checkout at configure time, `git describe` of it.
#include <string>

namespace codrive::app {

std::string versionText();

}  // namespace codrive::app
