// The A* planner: octile shortest paths, inflation by the robot radius, unknown space, remembered
// obstacles, the clearance cost, escaping the inflated zone.
#include "engine/mapping/path_planner.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace sar::mapping {
namespace {

constexpr double kRes = 0.05;
constexpr double kSqrt2 = 1.41421356237309504880;

/// A 60 x 60 map of 0.05 m cells over [0, 3]^2, all Free.
Costmap free_map() {
  Costmap map(Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(3.0, 3.0)), kRes);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) map.set(x, y, Costmap::kFree);
  return map;
}

/// A Lethal wall along column x, with a gap of rows [gap_lo, gap_hi).
void wall_with_gap(Costmap& map, int x, int gap_lo, int gap_hi) {
  for (int y = 0; y < map.height(); ++y)
    if (y < gap_lo || y >= gap_hi) map.set(x, y, Costmap::kLethal);
}

/// Plain shortest paths: radius 0.1 m, no margin, no clearance cost.
PlannerParams shortest(double radius = 0.1) { return {radius, 0.0, 0.0, 0.0}; }

TEST(PathPlanner, FindsTheOctileShortestPathInTheOpen) {
  const Costmap map = free_map();
  PathPlanner planner(map.geometry(), shortest());
  const auto path = planner.plan(map, {5, 5}, {50, 20});
  ASSERT_TRUE(path);
  const double octile = kRes * (45 + (kSqrt2 - 1.0) * 15);
  EXPECT_NEAR(path->length, octile, 1e-9);
  EXPECT_NEAR(path->cost, octile, 1e-9);
  EXPECT_EQ(path->cells.front(), Eigen::Vector2i(5, 5));
  EXPECT_EQ(path->cells.back(), Eigen::Vector2i(50, 20));
  for (std::size_t k = 1; k < path->cells.size(); ++k)
    EXPECT_LE((path->cells[k] - path->cells[k - 1]).cwiseAbs().maxCoeff(), 1)
        << "8-connected steps";
}

TEST(PathPlanner, GoesAroundAWallThroughAWideGap) {
  Costmap map = free_map();
  wall_with_gap(map, 30, 40, 60);  // gap rows 40-59 (1 m)
  PathPlanner planner(map.geometry(), shortest(0.2));
  const auto path = planner.plan(map, {10, 10}, {50, 10});
  ASSERT_TRUE(path);
  EXPECT_GT(path->length, 2.0);
  bool through_gap = false;
  for (const Eigen::Vector2i& c : path->cells) {
    EXPECT_GE(planner.clearance(c.x(), c.y()), planner.inflated_radius()) << c.transpose();
    if (c.x() == 30) through_gap = c.y() >= 40;
  }
  EXPECT_TRUE(through_gap);
}

TEST(PathPlanner, InflationBlocksAGapNarrowerThanTheRobot) {
  Costmap map = free_map();
  wall_with_gap(map, 30, 26, 34);  // a wall across the map with a 0.4 m gap (rows 26-33)
  PathPlanner wide(map.geometry(), shortest(0.25));  // 0.5 m across: does not fit 0.4 m
  EXPECT_FALSE(wide.plan(map, {10, 30}, {50, 30}));
  PathPlanner narrow(map.geometry(), shortest(0.1));  // 0.2 m across: fits
  const auto path = narrow.plan(map, {10, 30}, {50, 30});
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->length, kRes * 40, 1e-9) << "straight through the gap";
}

TEST(PathPlanner, UnknownCellsAreNotTraversable) {
  Costmap map = free_map();
  for (int y = 0; y < map.height(); ++y) map.set(30, y, Costmap::kUnknown);
  PathPlanner planner(map.geometry(), shortest());
  EXPECT_FALSE(planner.plan(map, {10, 30}, {50, 30})) << "an unknown band separates them";
  EXPECT_FALSE(planner.plan(map, {10, 30}, {30, 30})) << "an unknown goal";
  EXPECT_TRUE(planner.plan(map, {10, 30}, {20, 30}));
}

TEST(PathPlanner, NoPathToAnEnclosedGoal) {
  Costmap map = free_map();
  for (int k = 20; k <= 40; ++k) {
    map.set(k, 20, Costmap::kLethal);
    map.set(k, 40, Costmap::kLethal);
    map.set(20, k, Costmap::kLethal);
    map.set(40, k, Costmap::kLethal);
  }
  PathPlanner planner(map.geometry(), shortest());
  EXPECT_FALSE(planner.plan(map, {5, 5}, {30, 30}));
  planner.sweep(map, {5, 5});
  EXPECT_TRUE(std::isinf(planner.cost_to({30, 30})));
  EXPECT_FALSE(planner.path_to({30, 30}));
  EXPECT_TRUE(planner.plan(map, {30, 30}, {33, 33})) << "inside the box is fine";
}

TEST(PathPlanner, RemembersObstaclesAScanClearedAgainUntilReset) {
  Costmap map = free_map();
  wall_with_gap(map, 30, 60, 60);  // a full wall
  PathPlanner planner(map.geometry(), shortest());
  EXPECT_FALSE(planner.plan(map, {10, 30}, {50, 30}));
  for (int y = 0; y < map.height(); ++y) map.set(30, y, Costmap::kFree);  // "seen through"
  EXPECT_FALSE(planner.plan(map, {10, 30}, {50, 30})) << "the wall is remembered";
  planner.reset();
  EXPECT_TRUE(planner.plan(map, {10, 30}, {50, 30}));
}

TEST(PathPlanner, ClearanceCostKeepsThePathOffAWall) {
  Costmap map = free_map();
  for (int x = 0; x < map.width(); ++x) map.set(x, 20, Costmap::kLethal);  // a wall along y = 1.0
  PathPlanner plain(map.geometry(), shortest(0.1));
  PathPlanner careful(map.geometry(), {0.1, 0.0, 0.4, 3.0});
  // Both ends 0.15 m off the wall (3 cells): shortest hugs it, the careful path bows away.
  const auto a = plain.plan(map, {5, 23}, {55, 23});
  const auto b = careful.plan(map, {5, 23}, {55, 23});
  ASSERT_TRUE(a && b);
  int max_a = 0, max_b = 0;
  for (const auto& c : a->cells) max_a = std::max(max_a, c.y());
  for (const auto& c : b->cells) max_b = std::max(max_b, c.y());
  EXPECT_EQ(max_a, 23);
  EXPECT_GE(max_b, 27);
  EXPECT_GT(b->length, a->length);
  EXPECT_GT(b->cost, b->length);
}

TEST(PathPlanner, AStartInsideTheInflatedZoneLeavesItAndTheGoalMustBeClear) {
  Costmap map = free_map();
  for (int x = 0; x < map.width(); ++x) map.set(x, 20, Costmap::kLethal);
  PathPlanner planner(map.geometry(), shortest(0.2));  // 4 cells
  planner.remember_obstacles(map);
  ASSERT_FALSE(planner.traversable(map, 30, 22));
  const auto path = planner.plan(map, {30, 22}, {30, 40});
  ASSERT_TRUE(path) << "escapes from 0.1 m off the wall";
  EXPECT_FALSE(planner.plan(map, {30, 40}, {10, 22})) << "a goal in the inflated zone";
  EXPECT_FALSE(planner.plan(map, {30, 40}, {30, 20})) << "a goal on the wall";
}

TEST(PathPlanner, SweepCostsMatchAStar) {
  Costmap map = free_map();
  wall_with_gap(map, 30, 40, 60);
  PathPlanner planner(map.geometry(), {0.15, 0.05, 0.3, 2.0});
  const auto a = planner.plan(map, {10, 10}, {50, 12});
  ASSERT_TRUE(a);
  planner.sweep(map, {10, 10});
  EXPECT_NEAR(planner.cost_to({50, 12}), a->cost, 1e-9);
  const auto b = planner.path_to({50, 12});
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->cost, a->cost, 1e-9);
}

TEST(PathPlanner, SegmentClearSeesObstaclesAndUnknown) {
  Costmap map = free_map();
  map.set(30, 30, Costmap::kLethal);
  map.set(30, 10, Costmap::kUnknown);
  PathPlanner planner(map.geometry(), shortest());
  planner.remember_obstacles(map);
  const Eigen::Vector2d a(0.5, 1.525), b(2.5, 1.525), c(0.5, 0.525), d(2.5, 0.525);
  EXPECT_FALSE(planner.segment_clear(map, a, b, 0.1, true)) << "passes the obstacle";
  EXPECT_TRUE(planner.segment_clear(map, a + Eigen::Vector2d(0, 0.3), b + Eigen::Vector2d(0, 0.3),
                                    0.1, true));
  EXPECT_FALSE(planner.segment_clear(map, c, d, 0.1, false)) << "passes an unknown cell";
  EXPECT_TRUE(planner.segment_clear(map, c, d, 0.1, true));
}

}  // namespace
}  // namespace sar::mapping
