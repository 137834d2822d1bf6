// codrive report: figures and a lap-time table from the outputs in a directory.
#include <iostream>

#include "command.hpp"
#include "report/html_report.hpp"

namespace codrive::app {

void addReportCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("report", "figures and tables (HTML, SVG) from the outputs of optimize/simulate/compare");
  auto dir = std::make_shared<std::string>();
  sub->add_option("DIR", *dir, "output directory of a previous run")->required();
  sub->callback([&action, dir] {
    action = [dir] {
      std::cout << report::writeReport(*dir) << "\n";
      return 0;
    };
  });
}

}  // namespace codrive::app
