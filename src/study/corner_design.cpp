#include "study/corner_design.hpp"

#include <stdexcept>
#include <vector>

namespace codrive::study {

namespace {

bool powerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

int log2Of(int power_of_two) {
  int k = 0;
  while ((1 << k) < power_of_two) ++k;
  return k;
}

int popcount(unsigned v) {
  int n = 0;
  for (; v; v &= v - 1) ++n;
  return n;
}

/// The first `count` odd-sized subsets of k base factors (bit masks) in column order: by size,
/// each size in lexicographic order of its members.
std::vector<unsigned> oddSubsets(int k, std::size_t count) {
  std::vector<unsigned> out;
  for (int size = 1; size <= k && out.size() < count; size += 2) {
    std::vector<int> member(static_cast<std::size_t>(size));
    for (int q = 0; q < size; ++q) member[q] = q;
    for (;;) {
      unsigned mask = 0;
      for (int j : member) mask |= 1u << j;
      out.push_back(mask);
      if (out.size() == count) return out;
      int p = size - 1;  // the last member that can still move up
      while (p >= 0 && member[p] == k - size + p) --p;
      if (p < 0) break;
      ++member[p];
      for (int q = p + 1; q < size; ++q) member[q] = member[q - 1] + 1;
    }
  }
  return out;
}

}  // namespace

int cornerRunsNeeded(int factors) {
  int runs = 2;
  while (runs < 2 * factors) runs *= 2;
  return runs;
}

std::string cornerRunsProblem(int runs, int factors) {
  const int needed = cornerRunsNeeded(factors);
  if (powerOfTwo(runs) && runs >= needed) return "";
  return std::to_string(factors) + " axes vary, so the corners design needs a power of two of at least " +
         std::to_string(needed) + " runs (--runs " + std::to_string(needed) + ", or " + std::to_string(2 * needed) +
         ", ...), not " + std::to_string(runs);
}

int cornerLevel(int runs, int run, int factor) {
  if (!cornerRunsProblem(runs, factor + 1).empty() || run < 0 || run >= runs || factor < 0)
    throw std::invalid_argument("corner design: run " + std::to_string(run) + ", factor " + std::to_string(factor) +
                                " of " + std::to_string(runs) + " runs");
  const unsigned subset = oddSubsets(log2Of(runs), static_cast<std::size_t>(factor) + 1).back();
  // product of the base levels: -1 for each member whose bit of the run is clear
  const int minus = popcount(subset & ~static_cast<unsigned>(run));
  return minus % 2 == 0 ? 1 : -1;
}

std::vector<std::vector<int>> cornerDesign(int runs, int factors) {
  std::vector<std::vector<int>> d(static_cast<std::size_t>(runs), std::vector<int>(static_cast<std::size_t>(factors)));
  for (int i = 0; i < runs; ++i)
    for (int j = 0; j < factors; ++j) d[i][j] = cornerLevel(runs, i, j);
  return d;
}

}  // namespace codrive::study
