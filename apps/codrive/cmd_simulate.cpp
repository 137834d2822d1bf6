#include "command.hpp"

#include <stdexcept>

namespace codrive::app {

void addSimulateCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("simulate", "simulate (not yet available)");
  sub->callback([&action] { action = [] () -> int { throw std::runtime_error("simulate: not yet available"); }; });
}

}  // namespace codrive::app
