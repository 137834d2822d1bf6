// The plans the safety layer judges a car against: the car is off its plans only when it is off
// every plan made over the judged window, and a plan is read at the estimate's stamp.
#include <gtest/gtest.h>

#include "loop/components/plan_history.hpp"

namespace codrive::sim {
namespace {

/// A plan made at made_s: 40 stages of 25 ms from made_s, n rising at n_rate_mps, mu constant.
PlanMessage planAt(double made_s, double n0_m, double n_rate_mps, double mu_rad) {
  PlanMessage p;
  p.t_s = made_s;
  for (int k = 0; k < 40; ++k) {
    const double t = made_s + 0.025 * k;
    p.targets.t_s.push_back(t);
    p.plan_s_m.push_back(10.0 * (t - made_s));
    p.plan_n_m.push_back(n0_m + n_rate_mps * (t - made_s));
    p.plan_mu_rad.push_back(mu_rad);
  }
  return p;
}

TEST(PlanHistory, ReadsThePlanAtTheEstimatesStamp) {
  PlanHistory h;
  h.add(planAt(0.0, 0.1, 1.0, 0.05));
  const PlanOffset o = h.offset(-0.1, 0.0, 0.5, 0.8, 0.0);
  ASSERT_TRUE(o.valid);
  EXPECT_NEAR(o.n_m, 0.8 - (0.1 + 0.5), 1e-12);
  EXPECT_NEAR(o.mu_rad, -0.05, 1e-12);
}

TEST(PlanHistory, TheNearestOfThePlansInTheWindowCountsInNAndMuApart) {
  PlanHistory h;
  h.add(planAt(0.0, 0.0, 0.0, 0.0));
  h.add(planAt(0.025, 0.5, 0.0, 0.2));  // a plan that differs from the one before
  h.add(planAt(0.05, 0.3, 0.0, -0.1));
  h.add(planAt(0.2, 9.0, 0.0, 9.0));  // made after the window: not judged
  // the car at n 0.45, mu 0.15: nearest in n is the second plan, in mu the second too
  PlanOffset o = h.offset(0.0, 0.05, 0.5, 0.45, 0.15);
  ASSERT_TRUE(o.valid);
  EXPECT_NEAR(o.n_m, -0.05, 1e-12);
  EXPECT_NEAR(o.mu_rad, -0.05, 1e-12);
  // at n 0.0, mu -0.1: the first plan in n, the third in mu
  o = h.offset(0.0, 0.05, 0.5, 0.0, -0.1);
  EXPECT_NEAR(o.n_m, 0.0, 1e-12);
  EXPECT_NEAR(o.mu_rad, 0.0, 1e-12);
  // a window of one plan: the newest made by then, off it
  o = h.offset(0.05, 0.05, 0.5, 0.0, -0.1);
  EXPECT_NEAR(o.n_m, -0.3, 1e-12);
  EXPECT_NEAR(o.mu_rad, 0.0, 1e-12);
}

TEST(PlanHistory, NotValidWithoutAPlanOfTheWindowCoveringTheStamp) {
  PlanHistory h;
  EXPECT_FALSE(h.offset(0.0, 1.0, 0.5, 0.0, 0.0).valid);  // no plan yet
  h.add(planAt(0.0, 0.0, 0.0, 0.0));
  EXPECT_FALSE(h.offset(0.1, 0.2, 0.5, 0.0, 0.0).valid);  // none made in the window
  EXPECT_FALSE(h.offset(-0.1, 0.0, 2.0, 0.0, 0.0).valid); // the stamp past the plan's end
}

TEST(PlanHistory, MuOffsetsAreWrapped) {
  PlanHistory h;
  h.add(planAt(0.0, 0.0, 0.0, 3.1));
  const PlanOffset o = h.offset(0.0, 0.0, 0.5, 0.0, -3.1);
  ASSERT_TRUE(o.valid);
  EXPECT_NEAR(o.mu_rad, 2.0 * M_PI - 6.2, 1e-12);
}

}  // namespace
}  // namespace codrive::sim
