// The ladder table on runs made up so the answer is known by hand: paired differences over the
// same cars, their Student's t intervals, and the gap share closed.
#include <gtest/gtest.h>

#include <cmath>

#include "core/statistics.hpp"
#include "study/ladder.hpp"

namespace codrive::study {
namespace {

using nlohmann::json;

json run(int id, const std::string& stack, bool completed, double best_s) {
  return {{"id", id},
          {"stack", stack},
          {"completed", completed},
          {"best_lap_s", completed ? json(best_s) : json(nullptr)},
          {"mean_lap_s", completed ? json(best_s + 0.1) : json(nullptr)}};
}

TEST(Ladder, PairsEachStackWithTheBaselineOnTheSameCars) {
  // three cars; the paper's stack is 2, 1 and 3 s faster than the baseline on them, and the
  // baseline misses car 3, which the paper's stack completes
  const json runs = {run(0, "baseline", true, 22.0), run(0, "paper", true, 20.0), run(1, "baseline", true, 21.0),
                     run(1, "paper", true, 20.0),    run(2, "baseline", true, 23.0), run(2, "paper", true, 20.0),
                     run(3, "baseline", false, 0.0), run(3, "paper", true, 20.5)};
  const json tro = {{"baseline", 19.5}, {"paper", 18.0}};
  const json ladder = ladderTable(runs, {"baseline", "paper"}, tro);
  EXPECT_EQ(ladder.at("reference"), "baseline");
  ASSERT_EQ(ladder.at("rungs").size(), 2u);
  const json& base = ladder.at("rungs")[0];
  EXPECT_TRUE(base.at("vs_reference").is_null());
  EXPECT_EQ(base.at("completed_runs"), 3);
  EXPECT_DOUBLE_EQ(base.at("best_lap_mean_s").get<double>(), 22.0);

  const json& paper = ladder.at("rungs")[1];
  EXPECT_EQ(paper.at("completed_runs"), 4);
  EXPECT_NEAR(paper.at("mean_lap_mean_s").get<double>(), 20.225, 1e-12);
  const json& v = paper.at("vs_reference");
  EXPECT_EQ(v.at("cars"), 4);
  EXPECT_EQ(v.at("both_completed"), 3);
  // completion: +1 on car 3, 0 elsewhere: mean 0.25, sd 0.5, t(3) = 3.182
  EXPECT_DOUBLE_EQ(v.at("completion_diff_1").at("mean").get<double>(), 0.25);
  const double t3 = core::studentT975(3);
  EXPECT_NEAR(t3, 3.182, 0.01);
  EXPECT_NEAR(v.at("completion_diff_1").at("high").get<double>(), 0.25 + t3 * 0.5 / 2.0, 1e-12);
  // best lap: -2, -1, -3: mean -2, sd 1, t(2) = 4.303 over sqrt(3)
  const json& d = v.at("best_lap_diff_s");
  EXPECT_DOUBLE_EQ(d.at("mean").get<double>(), -2.0);
  const double half = core::studentT975(2) * 1.0 / std::sqrt(3.0);
  EXPECT_NEAR(half, 4.303 / std::sqrt(3.0), 0.02);
  EXPECT_NEAR(d.at("low").get<double>(), -2.0 - half, 1e-12);
  EXPECT_NEAR(d.at("high").get<double>(), -2.0 + half, 1e-12);
  // gap: the baseline's laps on those cars (22, 21, 23) less the paper's TRO (18): mean 4 s, of
  // which the paper's stack closes 2 s
  const json& share = v.at("gap_share_closed_1");
  EXPECT_DOUBLE_EQ(share.at("gap_s").get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(share.at("mean").get<double>(), 0.5);
  EXPECT_NEAR(share.at("low").get<double>(), (2.0 - half) / 4.0, 1e-12);
  EXPECT_NEAR(share.at("high").get<double>(), (2.0 + half) / 4.0, 1e-12);
  EXPECT_EQ(paper.at("vs_previous").at("stack"), "baseline");
}

TEST(Ladder, TheFirstStackIsTheReferenceWithoutABaselineAndOnePairHasNoInterval) {
  const json runs = {run(0, "paper", true, 20.0), run(0, "full", true, 19.5), run(1, "paper", false, 0.0),
                     run(1, "full", false, 0.0)};
  const json ladder = ladderTable(runs, {"paper", "full"}, {{"paper", 18.0}, {"full", 18.0}});
  EXPECT_EQ(ladder.at("reference"), "paper");
  const json& v = ladder.at("rungs")[1].at("vs_reference");
  EXPECT_EQ(v.at("both_completed"), 1);
  EXPECT_DOUBLE_EQ(v.at("best_lap_diff_s").at("mean").get<double>(), -0.5);
  EXPECT_TRUE(v.at("best_lap_diff_s").at("low").is_null()) << "one pair: no spread, no interval";
  EXPECT_DOUBLE_EQ(v.at("gap_share_closed_1").at("mean").get<double>(), 0.25);
  const json none = ladderTable({run(0, "paper", false, 0.0), run(0, "full", false, 0.0)}, {"paper", "full"},
                                {{"paper", 18.0}, {"full", 18.0}});
  EXPECT_TRUE(none.at("rungs")[1].at("vs_reference").at("best_lap_diff_s").is_null());
  EXPECT_TRUE(none.at("rungs")[1].at("best_lap_mean_s").is_null());
}

}  // namespace
}  // namespace codrive::study
