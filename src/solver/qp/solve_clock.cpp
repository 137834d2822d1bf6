#include "solver/qp/solve_clock.hpp"

#include <time.h>

#include <chrono>

namespace codrive::solver {

double clockSeconds(SolveClock clock) {
  if (clock == SolveClock::ThreadCpu) {
    timespec ts{};
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0) return static_cast<double>(ts.tv_sec) + 1e-9 * ts.tv_nsec;
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace codrive::solver
