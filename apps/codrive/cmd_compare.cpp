#include "command.hpp"

#include <stdexcept>

namespace codrive::app {

void addCompareCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("compare", "compare (not yet available)");
  sub->callback([&action] { action = [] () -> int { throw std::runtime_error("compare: not yet available"); }; });
}

}  // namespace codrive::app
