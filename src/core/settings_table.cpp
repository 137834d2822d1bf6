#include "core/settings_table.hpp"

namespace codrive::core {

std::pair<std::vector<std::string>, std::string> splitKey(const std::string& key) {
  std::vector<std::string> path;
  std::size_t begin = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', begin)) {
    path.push_back(key.substr(begin, dot - begin));
    begin = dot + 1;
  }
  return {path, key.substr(begin)};
}

}  // namespace codrive::core
