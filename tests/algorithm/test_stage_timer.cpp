// The stage timer: one entry per stage name in the order stages first ran, repeats summed, and
// a stopped stage no longer counts.

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/stage_timer.h"

namespace grabcut3d {
namespace {

TEST(StageTimer, EntriesInFirstRunOrderWithRepeatsSummed) {
  StageTimings timings;
  StageTimer timer(timings);
  for (int iteration = 0; iteration < 3; ++iteration) {
    { auto timing = timer.stage("data_term"); }
    { auto timing = timer.stage("max_flow"); }
  }
  { auto timing = timer.stage("weights"); }
  ASSERT_EQ(timings.size(), 3u);
  EXPECT_EQ(timings[0].first, "data_term");
  EXPECT_EQ(timings[1].first, "max_flow");
  EXPECT_EQ(timings[2].first, "weights");
  for (const auto& [name, seconds] : timings) EXPECT_GE(seconds, 0.0) << name;
}

TEST(StageTimer, AStoppedStageNoLongerCounts) {
  StageTimings timings;
  StageTimer timer(timings);
  double at_stop = 0.0;
  {
    auto timing = timer.stage("region");
    volatile double sink = 0.0;
    for (int i = 0; i < 100000; ++i) sink = sink + i;  // some time inside the stage
    timing.stop();
    at_stop = timings[0].second;
    timing.stop();  // a second stop adds nothing
    EXPECT_EQ(timings[0].second, at_stop);
  }
  EXPECT_EQ(timings[0].second, at_stop);  // nor does the end of the scope
  EXPECT_GT(at_stop, 0.0);
}

}  // namespace
}  // namespace grabcut3d
