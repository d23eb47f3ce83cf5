// The sweep's time left: each run at its own kind's measured pace.
#include "coordinator/sweep_progress.h"

#include <gtest/gtest.h>

namespace bdlc {
namespace {

TEST(SweepProgress, EachRunLeftTakesItsKindsRateElseTheSweepsRate) {
  // A reference of pt at 1000 units of work took 100 s: pt runs of 10 and
  // 100 units will take 1 s and 10 s, not 100 s each.
  std::vector<PlannedRun> plan = {{"box/pt", 1000}, {"box/pt", 10}, {"box/pt", 100}, {"box/bdlc", 4}};
  std::map<std::string, std::pair<double, double>> rates = {{"box/pt", {100, 1000}}};
  // bdlc is unknown yet: it takes the rate of all finished runs, 100 s for
  // 1000 units, 0.4 s for its 4 (the mean run would have said 100 s).
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 1, rates, 0), 1 + 10 + 0.4);
  // Run 1 has been going for 0.4 s; a run past its estimate counts 0.
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 1, rates, 0.4), 0.6 + 10 + 0.4);
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 1, rates, 5), 0 + 10 + 0.4);
  rates["box/bdlc"] = {20, 8};
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 3, rates, 0), 10);
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 4, rates, 0), 0) << "nothing left";
  // Two kinds known: an unknown one takes their pooled rate, 120 s / 1008.
  plan.push_back({"glossy/vpl", 1008});
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 4, rates, 0), 120);
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 0, {}, 0), 0) << "nothing finished: no estimate";
}

}  // namespace
}  // namespace bdlc
