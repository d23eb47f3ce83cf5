// The sweep's time left: each run at its own kind's measured pace.
#include "coordinator/sweep_progress.h"

#include <gtest/gtest.h>

namespace bdlc {
namespace {

TEST(SweepProgress, EachRunLeftTakesItsKindsRateElseTheMeanRun) {
  // A reference of pt at 1000 units of work took 100 s: pt runs of 10 and
  // 100 units will take 1 s and 10 s, not 100 s each. bdlc is unknown yet:
  // the mean run's 100 s.
  std::vector<PlannedRun> plan = {{"box/pt", 1000}, {"box/pt", 10}, {"box/pt", 100}, {"box/bdlc", 4}};
  std::map<std::string, std::pair<double, double>> rates = {{"box/pt", {100, 1000}}};
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 1, rates, 100, 0), 1 + 10 + 100);
  // Run 1 has been going for 0.4 s; a run past its estimate counts 0.
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 1, rates, 100, 0.4), 0.6 + 10 + 100);
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 1, rates, 100, 5), 0 + 10 + 100);
  rates["box/bdlc"] = {20, 8};
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 3, rates, 100, 0), 10);
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 4, rates, 100, 0), 0) << "nothing left";
}

}  // namespace
}  // namespace bdlc
