// The corners mode: a two-level fractional factorial of resolution IV (every column balanced,
// every column orthogonal to every product of two columns), its run counts, and the runs of a
// corners study (each varying range at an end, the levels independent of the seed).
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "study/corner_design.hpp"
#include "study/perturbation.hpp"
#include "study/study.hpp"
#include "study/study_config.hpp"

namespace codrive::study {
namespace {

TEST(CornerDesign, EveryColumnIsBalancedAndClearOfEveryTwoFactorInteraction) {
  for (int runs : {2, 4, 8, 16, 32, 64}) {
    const int factors = runs / 2;  // all the odd subsets: the largest design of this size
    const std::vector<std::vector<int>> d = cornerDesign(runs, factors);
    ASSERT_EQ(d.size(), static_cast<std::size_t>(runs));
    for (int a = 0; a < factors; ++a) {
      int plus = 0;
      for (int i = 0; i < runs; ++i) {
        ASSERT_TRUE(d[i][a] == 1 || d[i][a] == -1);
        plus += d[i][a] == 1;
      }
      EXPECT_EQ(2 * plus, runs) << runs << " runs, column " << a;
      for (int b = 0; b < factors; ++b)
        for (int c = b; c < factors; ++c) {
          if (a == b && b == c) continue;
          int dot = 0;  // column a against the product of columns b and c
          for (int i = 0; i < runs; ++i) dot += d[i][a] * d[i][b] * d[i][c];
          EXPECT_EQ(dot, 0) << runs << " runs: column " << a << " against " << b << " x " << c;
        }
    }
    // distinct columns: no main effect aliased with another
    for (int a = 0; a < factors; ++a)
      for (int b = a + 1; b < factors; ++b) {
        int dot = 0;
        for (int i = 0; i < runs; ++i) dot += d[i][a] * d[i][b];
        EXPECT_EQ(dot, 0) << runs << " runs: " << a << ", " << b;
      }
  }
}

TEST(CornerDesign, TheBaseFactorsComeFirstAndRunZeroIsAllMinimum) {
  const std::vector<std::vector<int>> d = cornerDesign(8, 4);
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_EQ(d[i][j], (i >> j & 1) ? 1 : -1) << i << " " << j;
    EXPECT_EQ(d[i][3], d[i][0] * d[i][1] * d[i][2]) << i;  // the triple {0, 1, 2}
  }
}

TEST(CornerDesign, RunsArePowersOfTwoOfAtLeastTwiceTheFactors) {
  EXPECT_EQ(cornerRunsNeeded(0), 2);
  EXPECT_EQ(cornerRunsNeeded(1), 2);
  EXPECT_EQ(cornerRunsNeeded(3), 8);
  EXPECT_EQ(cornerRunsNeeded(26), 64);
  EXPECT_EQ(cornerRunsNeeded(32), 64);
  EXPECT_EQ(cornerRunsNeeded(33), 128);
  EXPECT_EQ(cornerRunsProblem(64, 26), "");
  EXPECT_EQ(cornerRunsProblem(128, 26), "");
  const std::string few = cornerRunsProblem(32, 26), odd = cornerRunsProblem(100, 26);
  EXPECT_NE(few.find("26 axes vary"), std::string::npos) << few;
  EXPECT_NE(few.find("--runs 64"), std::string::npos) << few;
  EXPECT_NE(odd.find("power of two"), std::string::npos) << odd;
  EXPECT_NE(odd.find("not 100"), std::string::npos) << odd;
  EXPECT_THROW(cornerLevel(32, 0, 16), std::invalid_argument);  // 17 factors in 32 runs
  EXPECT_THROW(cornerLevel(32, 32, 0), std::invalid_argument);
}

TEST(CornerDesign, ACornersRunHasEachVaryingRangeAtAnEnd) {
  StudyConfig c = loadStudyConfig(CODRIVE_STUDY_YAML);
  c.ranges[0].min = c.ranges[0].max = 0.02;  // mass held: not a factor
  const std::vector<Range> factors = c.varyingRanges();
  ASSERT_EQ(factors.size(), 25u);
  const std::vector<std::vector<int>> d = cornerDesign(64, 25);
  for (int i = 0; i < 64; ++i) {
    const RunDraw run = cornerRun(c, 1, i, 64);
    EXPECT_EQ(run.noise_seed, drawRun(c, 1, i).noise_seed) << "the seed gives each run's noise";
    EXPECT_EQ(cornerRun(c, 99, i, 64).values, run.values) << "levels independent of the seed";
    EXPECT_EQ(run.value("mass_rel_1"), 0.02);
    EXPECT_EQ(run.value("map_noise_m"), 0.0);  // a map range that does not vary: no factor
    for (std::size_t f = 0; f < factors.size(); ++f)
      EXPECT_EQ(run.value(factors[f].name), d[i][f] > 0 ? factors[f].max : factors[f].min) << factors[f].name;
  }
  // the mode's checks, as codrive study makes them before any run
  EXPECT_NO_THROW(checkStudyMode(c, "corners", 64));
  EXPECT_NO_THROW(checkStudyMode(c, "random", 7));
  EXPECT_THROW(checkStudyMode(c, "corners", 50), InputError);
  EXPECT_THROW(checkStudyMode(c, "edges", 64), InputError);
  try {
    checkStudyMode(loadStudyConfig(CODRIVE_STUDY_YAML), "corners", 32);
    ADD_FAILURE() << "32 runs for 26 axes";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--runs 64"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace codrive::study
