// solve() must not touch the heap: counts calls of the global operator new around it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "random_ocp_qp.hpp"
#include "solver/qp/riccati_qp_solver.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace codrive::solver::test {
namespace {

TEST(QpAllocation, SolveDoesNotAllocate) {
  for (const bool fixed : {true, false}) {
    const OcpQpDims dims = OcpQpDims::uniform(40, 7, 3, 6, fixed);
    RandomQpOptions options;
    options.seed = 31;
    options.soft_fraction = 0.3;
    const OcpQp qp = randomOcpQp(dims, options);
    QpSettings settings;
    settings.warm_start = true;
    RiccatiQpSolver solver(dims, settings);
    OcpQpSolution sol(dims);
    const long before = g_allocations.load();
    const QpStatus status = solver.solve(qp, sol);
    const char* message = solver.stats().message;
    const QpStatus again = solver.solve(qp, sol);
    const long after = g_allocations.load();
    EXPECT_EQ(status, QpStatus::Solved) << message;
    EXPECT_EQ(again, QpStatus::Solved) << solver.stats().message;
    EXPECT_EQ(after - before, 0) << (fixed ? "fixed" : "free") << " initial state";
  }
}

}  // namespace
}  // namespace codrive::solver::test
