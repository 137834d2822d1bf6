#include "version.hpp"

namespace codrive::app {

std::string versionText() {
  const std::string describe = CODRIVE_GIT_DESCRIBE;
  return std::string("codrive ") + CODRIVE_VERSION + (describe.empty() ? "" : " (git " + describe + ")");
}

}  // namespace codrive::app
