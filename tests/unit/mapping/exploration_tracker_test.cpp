// The exploration deltas between steps (state indices 40-41, docs/architecture.md §6) on a
// hand-worked example.
#include "engine/mapping/exploration_tracker.h"

#include <gtest/gtest.h>

#include "tests/unit/mapping/scan_fixture.h"

namespace sar::mapping {
namespace {

using test::box;

const Eigen::AlignedBox2d kOpen = box(-10.0, -10.0, 10.0, 10.0);

TEST(ExplorationTracker, DeltasAreZeroAtEpisodeStart) {
  Costmap map(kOpen, 0.5);
  ExplorationTracker tracker{MappingConfig{}};
  const ExplorationStep first = tracker.update(map, kOpen, {0.0, 0.0});
  EXPECT_EQ(first.exploring_decrease, 0.0);
  EXPECT_EQ(first.sensing_increase, 0.0);
  EXPECT_DOUBLE_EQ(first.state.exploring_unknown_area, 32.0);

  // After a reset the next update is a first one again, however far the robot jumped.
  test::fill(map, box(-3.0, -3.0, 3.0, 3.0), Costmap::kFree);
  tracker.reset();
  const ExplorationStep again = tracker.update(map, kOpen, {4.0, 4.0});
  EXPECT_EQ(again.exploring_decrease, 0.0);
  EXPECT_EQ(again.sensing_increase, 0.0);
}

TEST(ExplorationTracker, StandingStillWithoutNewKnowledgeGivesNoDeltas) {
  Costmap map(kOpen, 0.5);
  ExplorationTracker tracker{MappingConfig{}};
  tracker.update(map, kOpen, {0.0, 0.0});
  const ExplorationStep s = tracker.update(map, kOpen, {0.0, 0.0});
  EXPECT_EQ(s.exploring_decrease, 0.0);
  EXPECT_EQ(s.sensing_increase, 0.0);
}

// Everything west of x = 3 is known. Grid cells are 4 m², so a delta of 1 is one grid cell's worth.
TEST(ExplorationTracker, DeltasOnAHandWorkedExample) {
  Costmap map(kOpen, 0.5);
  test::fill(map, box(-10.0, -10.0, 3.0, 10.0), Costmap::kFree);
  ExplorationTracker tracker{MappingConfig{}};

  // Step 0 at (0, 0): only the sensing ring's east column x in [3, 5] is unknown: 5 cells, 20 m².
  const ExplorationStep s0 = tracker.update(map, kOpen, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(s0.state.exploring_unknown_area, 0.0);
  EXPECT_DOUBLE_EQ(s0.state.sensing_unknown_area, 20.0);

  // Step 1: forward 2 m east, and the scans clear the east exploring cell x in [3, 5], y in [-1,
  // 1]. On the old map at (2, 0): exploring ring unknown = its column x in [3, 5], 3 cells (12 m²);
  // sensing ring unknown = x in [3, 5] at rows 0 and 4, and all of x in [5, 7]: 7 cells (28 m²).
  test::fill(map, box(3.0, -1.0, 5.0, 1.0), Costmap::kFree);
  const ExplorationStep s1 = tracker.update(map, kOpen, {2.0, 0.0});
  EXPECT_DOUBLE_EQ(s1.sensing_increase, (28.0 - 20.0) / 4.0);
  EXPECT_DOUBLE_EQ(s1.exploring_decrease, (12.0 - 8.0) / 4.0);
  EXPECT_EQ(s1.state.exploring[4], 0.0);  // east
  EXPECT_EQ(s1.state.exploring[2], 1.0);  // north-east
  EXPECT_EQ(s1.state.exploring[7], 1.0);  // south-east

  // Step 2: a turn on the spot that clears the north-east cell: exploring reward only.
  test::fill(map, box(3.0, 1.0, 5.0, 3.0), Costmap::kFree);
  const ExplorationStep s2 = tracker.update(map, kOpen, {2.0, 0.0});
  EXPECT_DOUBLE_EQ(s2.exploring_decrease, 1.0);
  EXPECT_DOUBLE_EQ(s2.sensing_increase, 0.0);
  EXPECT_EQ(s2.state.exploring[2], 0.0);

  // Step 3: back to (0, 0), nothing new seen. The sensing ring there holds x in [3, 5] at rows
  // 0, 3 and 4 (12 m²) against 28 m² at (2, 0): retreating into known space costs 4 cells' worth.
  const ExplorationStep s3 = tracker.update(map, kOpen, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(s3.exploring_decrease, 0.0);
  EXPECT_DOUBLE_EQ(s3.sensing_increase, (12.0 - 28.0) / 4.0);
}

}  // namespace
}  // namespace sar::mapping
