#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <memory>

namespace codrive::app {

std::function<void(double)> progressPrinter(const std::string& label) {
  const bool tty = isatty(fileno(stderr));
  auto last = std::make_shared<int>(-1);
  return [label, tty, last](double f) {
    const int pct = static_cast<int>(100.0 * f);
    if (tty) {
      if (pct == *last) return;
      const int bar = pct / 4;
      std::fprintf(stderr, "\r%-10s [%-25s] %3d%%", label.c_str(), std::string(bar, '=').c_str(), pct);
      std::fflush(stderr);
    } else if (pct / 25 != *last / 25) {
      std::fprintf(stderr, "%s: %d%%\n", label.c_str(), pct);
    }
    *last = pct;
  };
}

void progressDone() {
  if (isatty(fileno(stderr))) std::fprintf(stderr, "\n");
}

}  // namespace codrive::app
