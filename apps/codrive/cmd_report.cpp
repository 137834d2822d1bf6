// codrive report: one self-contained HTML page of figures from the outputs in a directory.
#include <iostream>

#include "command.hpp"
#include "report/html_report.hpp"

namespace codrive::app {

void addReportCommand(CLI::App& root, Action& action) {
  auto* sub = root.add_subcommand("report", "DIR/report.html: figures, tables and a replay of the outputs of compare/simulate/optimize/study");
  auto dir = std::make_shared<std::string>();
  sub->add_option("DIR", *dir, "the --out directory of a compare, simulate, optimize or study run")->required();
  sub->callback([&action, dir] {
    action = [dir] {
      std::cout << report::writeReport(*dir, reportAssets()) << "\n";
      return 0;
    };
  });
}

}  // namespace codrive::app
