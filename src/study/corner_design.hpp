#pragma once
// The corners mode's design: a two-level fractional factorial of resolution IV. With 2^k runs
// and k base factors (run i's base factor j at +1 when bit j of i is set, else -1), each column
// is the product of the base factors in an odd-sized subset of them: the k singletons first,
// then the triples, the quintuples, ..., each size in lexicographic order. The 2^(k-1) odd
// subsets give as many columns. The product of three such columns is again the product over a
// subset of odd size (the symmetric difference of three odd sets), never the empty one, so every
// column is orthogonal to every product of two columns: each main effect is clear of every
// two-factor interaction. Each column is balanced (half its runs at +1).
#include <string>
#include <vector>

namespace codrive::study {

/// The smallest number of runs the design needs for `factors` factors: a power of two, at
/// least 2 and at least 2 x factors.
int cornerRunsNeeded(int factors);

/// "" when `runs` can hold `factors` factors, else why not (naming the count needed).
std::string cornerRunsProblem(int runs, int factors);

/// Level (+1 or -1) of factor `factor` in run `run` of the design with `runs` runs. Requires
/// cornerRunsProblem(runs, factor + 1) to be empty (std::invalid_argument otherwise).
int cornerLevel(int runs, int run, int factor);

/// The whole design: [run][factor] of +1 / -1.
std::vector<std::vector<int>> cornerDesign(int runs, int factors);

}  // namespace codrive::study
