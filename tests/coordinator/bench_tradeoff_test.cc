// Reading speed-against-error curves: exact on power laws between budgets,
// extrapolated only for unbiased methods, and the two readings inverse.
#include "coordinator/bench_tradeoff.h"

#include <cmath>

#include <gtest/gtest.h>

namespace bdlc {
namespace {

// relMSE = a · t^-k at the given times.
std::vector<TradeoffPoint> PowerLaw(double a, double k, std::vector<double> times) {
  std::vector<TradeoffPoint> c;
  for (double t : times) c.push_back({t, a * std::pow(t, -k)});
  return c;
}

TEST(Tradeoff, BetweenBudgetsAPowerLawIsReadExactly) {
  // Out of order on purpose: the curve is sorted by the reader.
  std::vector<TradeoffPoint> c = PowerLaw(0.3, 0.8, {40, 2, 10});
  for (double t : {2.0, 3.7, 10.0, 25.0, 40.0}) {
    auto r = RelMseAtTime(c, t, false);
    ASSERT_TRUE(r) << t;
    EXPECT_NEAR(r->value, 0.3 * std::pow(t, -0.8), 1e-12 * r->value) << t;
    EXPECT_FALSE(r->extrapolated);
    auto back = TimeAtRelMse(c, r->value, false);
    ASSERT_TRUE(back);
    EXPECT_NEAR(back->value, t, 1e-9 * t);
  }
}

TEST(Tradeoff, OnlyUnbiasedMethodsAreExtrapolatedAndAsOneOverTime) {
  std::vector<TradeoffPoint> c = PowerLaw(1.0, 1.0, {4, 16});
  // A biased method's error levels off at its bias: past its largest
  // budget, at most that budget's error; short of its smallest budget, at
  // least that budget's error; to an error its smallest budget beat, at most
  // that budget's time; nothing below its least error.
  auto longer = RelMseAtTime(c, 64, false);
  ASSERT_TRUE(longer);
  EXPECT_TRUE(longer->at_most);
  EXPECT_FALSE(longer->extrapolated);
  EXPECT_DOUBLE_EQ(longer->value, 1.0 / 16);
  auto shorter = RelMseAtTime(c, 1, false);
  ASSERT_TRUE(shorter);
  EXPECT_TRUE(shorter->at_least);
  EXPECT_FALSE(shorter->at_most || shorter->extrapolated);
  EXPECT_DOUBLE_EQ(shorter->value, 1.0 / 4);
  EXPECT_FALSE(TimeAtRelMse(c, 1e-3, false));
  auto easy = TimeAtRelMse(c, 0.5, false);
  ASSERT_TRUE(easy);
  EXPECT_TRUE(easy->at_most);
  EXPECT_NEAR(easy->value, 4, 1e-12);
  EXPECT_FALSE(RelMseAtTime(c, 8, false)->at_most || RelMseAtTime(c, 8, false)->at_least)
      << "inside the budgets: a reading, not a bound";
  auto far = RelMseAtTime(c, 64, true);
  ASSERT_TRUE(far);
  EXPECT_TRUE(far->extrapolated);
  EXPECT_NEAR(far->value, 1.0 / 64, 1e-12);
  auto near = RelMseAtTime(c, 1, true);
  ASSERT_TRUE(near);
  EXPECT_NEAR(near->value, 1.0, 1e-12);
  auto slow = TimeAtRelMse(c, 1e-3, true);  // 16 s for 1/16: 1000 s for 1e-3
  ASSERT_TRUE(slow);
  EXPECT_TRUE(slow->extrapolated);
  EXPECT_NEAR(slow->value, 1000, 1e-9);
}

TEST(Tradeoff, ABudgetThatMeasuredMoreErrorIsNotReadBackwards) {
  // 4 s: 1e-2; 8 s: 1.2e-2 (noise); 16 s: 2e-3. The 8 s budget took longer
  // for more error: the time to an error is read from 4 s and 16 s alone.
  std::vector<TradeoffPoint> c = {{4, 1e-2}, {8, 1.2e-2}, {16, 2e-3}};
  auto r = TimeAtRelMse(c, 5e-3, false);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->value, 4 * std::pow(4.0, std::log(2.0) / std::log(5.0)), 1e-9) << "log-log between 4 s and 16 s";
  auto above = TimeAtRelMse(c, 1.1e-2, false);  // above every kept point's error: the 4 s budget beat it
  ASSERT_TRUE(above);
  EXPECT_TRUE(above->at_most);
  EXPECT_NEAR(above->value, 4, 1e-12);
}

TEST(Tradeoff, EmptyOrNonPositiveInputGivesNoReading) {
  EXPECT_FALSE(RelMseAtTime({}, 1, true));
  EXPECT_FALSE(RelMseAtTime({{0, 1}, {-1, 2}, {3, 0}}, 1, true));
  EXPECT_FALSE(RelMseAtTime(PowerLaw(1, 1, {1, 2}), 0, true));
  EXPECT_FALSE(TimeAtRelMse(PowerLaw(1, 1, {1, 2}), -1, true));
  auto single = RelMseAtTime({{5, 0.01}}, 5, false);
  ASSERT_TRUE(single);
  EXPECT_DOUBLE_EQ(single->value, 0.01);
}

TEST(Tradeoff, TheHeadlineNamesTheLeastErrorAtEqualTimeAndTheBoundsItRestsOn) {
  // indirect-light.xml in boxes.yaml: bdlc's largest budget took 4.5 s,
  // vpl's smallest 4.6 s. vpl is still compared, by its lower bound.
  std::vector<MethodTradeoff> m = {{"vpl", {{4.6, 9e-4}, {5.0, 5e-4}}, false},
                                   {"bdlc", {{4.2, 9e-4}, {4.5, 3e-4}}, false},
                                   {"bdpt", {{1, 8e-3}, {4, 2e-3}}, true},
                                   {"bdlc-kk", {{6.0, 1.5e-3}}, false}};
  EXPECT_EQ(EqualTimeHeadline("indirect", "bdlc", 4.5, m),
            "indirect: at equal time (4.5 s, bdlc's largest budget), bdlc has the least relMSE, 0.0003: 3.00× less "
            "than the next, vpl (at least: its smallest budget is slower) (0.0009)");
  // With vpl faster, its error at most that of its largest budget, and
  // bdpt extrapolated as 1/time.
  m[0].points = {{2, 9e-4}, {3, 6e-4}};
  m[2].points = {{1, 8e-3}, {2, 4e-3}};
  EXPECT_EQ(EqualTimeHeadline("indirect", "bdlc", 4.5, m),
            "indirect: at equal time (4.5 s, bdlc's largest budget), bdlc has the least relMSE, 0.0003: 2.00× less "
            "than the next, vpl (at most: its largest budget is faster) (0.0006)");
  // A lower bound under every other reading shows no method best.
  m[0].points = {{4.6, 1e-4}, {5.0, 8e-5}};
  EXPECT_EQ(EqualTimeHeadline("indirect", "bdlc", 4.5, m),
            "indirect: at equal time (4.5 s, bdlc's largest budget), no method is shown to have the least relMSE: "
            "vpl's is at least 0.0001 (its smallest budget is slower), under the next, bdlc (0.0003)");
  // One reading only; the rest named.
  EXPECT_EQ(EqualTimeHeadline("box", "bdlc", 4.5, {{"bdlc", {{4.5, 3e-4}}, false}, {"pt", {}, true}}),
            "box: at 4.5 s only bdlc has a reading; no reading at that time for pt");
}

}  // namespace
}  // namespace bdlc
