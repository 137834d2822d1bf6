#include "command.hpp"

#include <stdexcept>

namespace codrive::app {

void addOptimizeCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("optimize", "optimize (not yet available)");
  sub->callback([&action] { action = [] () -> int { throw std::runtime_error("optimize: not yet available"); }; });
}

}  // namespace codrive::app
