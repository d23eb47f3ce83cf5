// The sweep's time left (each run at the pace of the closest runs timed), and the plan it is kept to.
#include "coordinator/sweep_progress.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace bdlc {
namespace {

TEST(SweepProgress, EachRunTakesThePaceOfTheClosestRunsTimed) {
  // A reference of pt at 1000 units of work took 100 s: pt runs of 10 and
  // 100 units will take 1 s and 10 s, not 100 s each.
  std::vector<PlannedRun> plan = {{"box", "pt", false, 1000}, {"box", "pt", false, 10},
                                  {"box", "pt", false, 100}, {"box", "bdlc", true, 4}};
  SweepPace pace;
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 0, pace, 0), 0) << "nothing timed: no estimate";
  pace.Add(plan[0], 100);
  // bdlc, untimed, takes the pace of all runs timed: 100 s for 1000 units.
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 1, pace, 0), 1 + 10 + 0.4);
  // Run 1 has been going for 0.4 s; a run past its estimate counts 0.
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 1, pace, 0.4), 0.6 + 10 + 0.4);
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 1, pace, 5), 0 + 10 + 0.4);
  pace.Add(plan[3], 20);  // 5 s a unit: bdlc's own pace from now on
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 3, pace, 0), 20);
  EXPECT_DOUBLE_EQ(SecondsLeft(plan, 4, pace, 0), 0) << "nothing left";
}

TEST(SweepProgress, AnUntimedRunTakesItsMethodsPaceElseItsFamilysElseAll) {
  SweepPace pace;
  pace.Add({"box", "pt", false, 1000}, 10);    // 0.01 s a unit
  pace.Add({"box", "vpl", true, 100}, 100);    // 1 s a unit
  pace.Add({"box", "bdlc", true, 100}, 300);   // 3 s a unit
  // Its scene and method: bdlc on box.
  EXPECT_DOUBLE_EQ(pace.Estimate({"box", "bdlc", true, 10}), 30);
  // Its method on other scenes: bdlc on glossy, as on box.
  EXPECT_DOUBLE_EQ(pace.Estimate({"glossy", "bdlc", true, 10}), 30);
  // Its family: bdlc-kk, a lightcut method, at vpl's and bdlc's 2 s a
  // unit; bdpt, a sampling method, at pt's pace.
  EXPECT_DOUBLE_EQ(pace.Estimate({"glossy", "bdlc-kk", true, 10}), 20);
  EXPECT_DOUBLE_EQ(pace.Estimate({"glossy", "bdpt", false, 1000}), 10);
  // No run of its family timed: the pace of all runs (here vpl's).
  SweepPace lightcuts_only;
  lightcuts_only.Add({"box", "vpl", true, 100}, 100);
  EXPECT_DOUBLE_EQ(lightcuts_only.Estimate({"box", "pt", false, 50}), 50);
}

TEST(SweepProgress, RunsKeptFromBeforeSetThePaceWithTheirRecordedTime) {
  // A resumed sweep whose references were kept: the pt runs after them are
  // priced at the references' pace, not at the lightcut runs'.
  std::vector<PlannedRun> plan = {{"box", "pt", false, 1000}, {"box", "vpl", true, 10}, {"box", "pt", false, 100}};
  SweepProgress progress(plan);
  progress.Kept("box", "pt", 100);
  progress.Start("box", "vpl", "box-vpl");
  progress.Done(50);
  EXPECT_EQ(progress.kept(), 1u);
  EXPECT_EQ(progress.rendered(), 1u);
  // pt at its kept reference's 0.1 s a unit; at vpl's 5 s it would be 500 s.
  EXPECT_DOUBLE_EQ(progress.SecondsToGo(), 10);
  // A run the plan does not have next is a bug of the sweep, not a guess.
  EXPECT_THROW(progress.Start("box", "vpl", "box-vpl"), std::logic_error);
  progress.Start("box", "pt", "box-pt");
  progress.Done(10);
  EXPECT_THROW(progress.Kept("box", "pt", 1), std::logic_error) << "beyond the plan";
}

}  // namespace
}  // namespace bdlc
