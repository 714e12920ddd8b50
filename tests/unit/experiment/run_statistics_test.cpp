// Quartiles of steps-to-goal with runs that never get there, and per-step quartile curves.
#include "engine/experiment/run_statistics.h"

#include <gtest/gtest.h>

namespace sar::experiment {
namespace {

TEST(RunStatistics, QuantilesInterpolateBetweenOrderStatisticsAsNumpyDoes) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.75), 7.0);
}

TEST(RunStatistics, RunsThatNeverReachTheGoalSortLastAndHideTheQuantilesAmongThem) {
  const Quartiles q = steps_quartiles({300, -1, 100, 200, -1});
  EXPECT_EQ(q.runs, 5);
  EXPECT_EQ(q.successes, 3);
  EXPECT_DOUBLE_EQ(q.success_rate(), 0.6);
  ASSERT_TRUE(q.q1 && q.median);
  EXPECT_DOUBLE_EQ(*q.q1, 200.0);      // 100 200 [300] never never: q1 at position 1
  EXPECT_DOUBLE_EQ(*q.median, 300.0);  // position 2
  EXPECT_FALSE(q.q3.has_value());      // position 3 is a run that never got there
  EXPECT_FALSE(steps_quartiles({-1, -1}).median.has_value());
  EXPECT_EQ(steps_quartiles({}).runs, 0);
}

TEST(RunStatistics, ShortRunsHoldTheirLastValueInTheCurves) {
  const QuartileCurves c = quartile_curves({{0.1, 0.5}, {0.2, 0.4, 0.6, 0.8}, {0.3, 0.3, 0.3}}, 4);
  ASSERT_EQ(c.median.size(), 4u);
  EXPECT_DOUBLE_EQ(c.median[0], 0.2);
  EXPECT_DOUBLE_EQ(c.median[3], 0.5);  // 0.5 (held), 0.8, 0.3 (held)
  EXPECT_DOUBLE_EQ(c.q1[3], 0.4);
  EXPECT_DOUBLE_EQ(c.q3[3], 0.65);
}

}  // namespace
}  // namespace sar::experiment
