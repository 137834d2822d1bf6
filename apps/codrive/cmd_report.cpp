#include "command.hpp"

#include <stdexcept>

namespace codrive::app {

void addReportCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("report", "report (not yet available)");
  sub->callback([&action] { action = [] () -> int { throw std::runtime_error("report: not yet available"); }; });
}

}  // namespace codrive::app
