#pragma once
// Progress of long runs on stderr: a bar when stderr is a terminal, sparse lines otherwise.
#include <functional>
#include <string>

namespace codrive::app {

std::function<void(double)> progressPrinter(const std::string& label);
void progressDone();

}  // namespace codrive::app
