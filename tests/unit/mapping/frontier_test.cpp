// Frontier detection: free cells 4-adjacent to unknown, 8-connected clusters, the size filter,
// centroids and goals; the map is only read.
#include "engine/mapping/frontier.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "engine/mapping/path_planner.h"
#include "engine/world/world_loader.h"

namespace sar::mapping {
namespace {

constexpr std::uint8_t kFree = Costmap::kFree;
constexpr std::uint8_t kLethal = Costmap::kLethal;

/// A 10 x 10 all-unknown map of 0.1 m cells over [0, 1]^2.
Costmap unknown_map() {
  return Costmap(Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 1.0)), 0.1);
}

/// Sets every cell of [x0, x1) x [y0, y1) to value.
void fill(Costmap& map, int x0, int y0, int x1, int y1, std::uint8_t value) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) map.set(x, y, value);
}

TEST(Frontier, AFreeCellWithAnUnknownEdgeNeighbourIsAFrontier) {
  Costmap map = unknown_map();
  fill(map, 0, 0, 5, 10, kFree);  // west half known free
  for (int y = 0; y < 10; ++y) {
    EXPECT_TRUE(FrontierFinder::is_frontier(map, 4, y)) << "row " << y;
    EXPECT_FALSE(FrontierFinder::is_frontier(map, 3, y)) << "row " << y;
    EXPECT_FALSE(FrontierFinder::is_frontier(map, 5, y)) << "unknown cells are no frontier";
  }
}

TEST(Frontier, UnknownOnlyAtACornerIsNoFrontier) {
  Costmap map = unknown_map();
  fill(map, 0, 0, 10, 10, kFree);
  map.set(5, 5, Costmap::kUnknown);
  EXPECT_TRUE(FrontierFinder::is_frontier(map, 4, 5));
  EXPECT_TRUE(FrontierFinder::is_frontier(map, 5, 6));
  EXPECT_FALSE(FrontierFinder::is_frontier(map, 4, 4)) << "diagonal neighbour only";
  EXPECT_FALSE(FrontierFinder::is_frontier(map, 6, 6)) << "diagonal neighbour only";
}

TEST(Frontier, LethalCellsAndTheGridEdgeMakeNoFrontier) {
  Costmap map = unknown_map();
  fill(map, 0, 0, 5, 10, kFree);
  fill(map, 5, 0, 6, 10, kLethal);  // a wall between the free half and the unknown
  FrontierFinder finder;
  EXPECT_TRUE(finder.find(map).empty());
  Costmap all_free = unknown_map();
  fill(all_free, 0, 0, 10, 10, kFree);
  EXPECT_TRUE(finder.find(all_free).empty()) << "off-grid is not unknown";
}

TEST(Frontier, ADiagonalChainIsOneClusterThroughEightConnectivity) {
  Costmap map = unknown_map();
  for (int k = 0; k < 6; ++k) map.set(2 + k, 1 + k, kFree);  // free cells touching only at corners
  FrontierFinder finder;
  const auto& clusters = finder.find(map);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].size, 6);
  EXPECT_NEAR(clusters[0].centroid.x(), 0.1 * (2 + 2.5 + 0.5), 1e-12);
  EXPECT_NEAR(clusters[0].centroid.y(), 0.1 * (1 + 2.5 + 0.5), 1e-12);
}

TEST(Frontier, ClustersSmallerThanTheMinimumAreDropped) {
  Costmap map = unknown_map();
  fill(map, 0, 0, 3, 10, kFree);  // a 10-cell frontier column at x = 2
  fill(map, 7, 0, 9, 2, kFree);   // a 2 x 2 free patch: 4 frontier cells
  FrontierFinder keep_all({1, 0.5});
  ASSERT_EQ(keep_all.find(map).size(), 2u);
  FrontierFinder big_only({5, 0.5});
  const auto& kept = big_only.find(map);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].size, 10);
  EXPECT_EQ(big_only.cluster_at(2, 3), 0);
  EXPECT_EQ(big_only.cluster_at(7, 0), -1) << "a dropped cluster's cells belong to none";
  EXPECT_TRUE(big_only.frontier_near({4, 3}, 0.2));
  EXPECT_FALSE(big_only.frontier_near({8, 1}, 0.2));
}

TEST(Frontier, TheGoalIsTheTraversableClusterCellNearestTheCentroid) {
  Costmap map = unknown_map();
  fill(map, 0, 0, 3, 10, kFree);  // frontier column x = 2, centroid (0.25, 0.5)
  FrontierFinder finder({1, 0.5});
  const Frontier any = finder.find(map)[0];
  ASSERT_TRUE(any.has_goal);
  EXPECT_EQ(any.goal.x(), 2);
  EXPECT_TRUE(any.goal.y() == 4 || any.goal.y() == 5);
  // Rows 2-6 not traversable: the nearest remaining cell of the column (row 7, 0.25 m off).
  const Frontier f = finder.find(map, [](int, int y) { return y < 2 || y > 6; })[0];
  ASSERT_TRUE(f.has_goal);
  EXPECT_EQ(f.goal, Eigen::Vector2i(2, 7));
  // No cluster cell traversable: the nearest traversable cell within the search radius.
  const Frontier g = finder.find(map, [](int x, int y) { return x == 0 && y == 5; })[0];
  ASSERT_TRUE(g.has_goal);
  EXPECT_EQ(g.goal, Eigen::Vector2i(0, 5));
  const Frontier none = finder.find(map, [](int x, int) { return x == 9; })[0];
  EXPECT_FALSE(none.has_goal) << "x = 9 lies beyond the 0.5 m search radius";
}

TEST(Frontier, FindingLeavesTheMapUntouched) {
  Costmap map = unknown_map();
  fill(map, 0, 0, 4, 6, kFree);
  fill(map, 4, 0, 5, 3, kLethal);
  std::vector<std::uint8_t> before(map.data(), map.data() + map.width() * map.height());
  FrontierFinder finder;
  EXPECT_FALSE(finder.find(map).empty());
  EXPECT_EQ(0, std::memcmp(before.data(), map.data(), before.size()));
  EXPECT_EQ(map.count(Costmap::kUnknown), 100 - 24 - 3);
}

// On the 40 x 40 m warehouse (800 x 800 cells), known everywhere but its north-east room: the
// finder finds that room's frontier at its doors, and the planner plans from the start in the
// south-west room to it, through the doorways of the cross walls.
TEST(Frontier, OnThe40MWarehouseFindsTheFarRoomsFrontierAndAPathThroughTheDoorsToIt) {
  const world::World w =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/warehouse_40.yaml");
  Costmap map(w.bounds, 0.05);
  ASSERT_EQ(map.width(), 800);
  ASSERT_EQ(map.height(), 800);
  // Obstacles lethal, free space free; the room x > 7.1, y > 6.1 (walled off at x = 7 only by the
  // unknown) stays unknown.
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const Eigen::Vector2d c = map.cell_to_world(x, y);
      if (c.x() > 7.5 && c.y() > 6.1) continue;
      map.set(x, y, w.blocked(c, 0.0) ? kLethal : kFree);
    }
  PathPlanner planner(map.geometry(), PlannerParams{});
  planner.remember_obstacles(map);
  FrontierFinder finder(FrontierParams{5, 0.5});
  const auto& frontiers =
      finder.find(map, [&](int x, int y) { return planner.traversable(map, x, y); });
  ASSERT_FALSE(frontiers.empty());
  // Every frontier borders the unknown room: its open west side or the door south of it.
  for (const Eigen::Vector2i& c : finder.cells()) {
    const Eigen::Vector2d p = map.cell_to_world(c.x(), c.y());
    EXPECT_TRUE(p.x() > 7.4 && p.y() > 6.0) << p.transpose();
  }
  // The largest is the open side x = 7.5 (13.7 m, the other is the 1.5 m door).
  const Frontier* best = nullptr;
  for (const Frontier& f : frontiers)
    if (f.has_goal && (best == nullptr || f.size > best->size)) best = &f;
  ASSERT_NE(best, nullptr);
  const auto start = map.world_to_cell(w.start.position());
  ASSERT_TRUE(start);
  const auto path = planner.plan(map, *start, best->goal);
  ASSERT_TRUE(path);
  const Eigen::Vector2d goal = map.cell_to_world(best->goal.x(), best->goal.y());
  EXPECT_GT(path->length, (goal - w.start.position()).norm());
  // It crosses both cross walls (y = -6 and y = 6) inside a doorway, and only cells it may use.
  int crossings = 0;
  for (std::size_t k = 1; k < path->cells.size(); ++k) {
    const Eigen::Vector2i& c = path->cells[k];
    EXPECT_TRUE(planner.traversable(map, c.x(), c.y()) || k + 1 == path->cells.size());
    const double y0 = map.cell_to_world(0, path->cells[k - 1].y()).y();
    const double y1 = map.cell_to_world(0, c.y()).y();
    for (const double wall : {-6.0, 6.0}) {
      if ((y0 - wall) * (y1 - wall) > 0.0) continue;
      ++crossings;
      const double x = map.cell_to_world(c.x(), 0).x();
      const bool in_door =
          wall < 0.0 ? (x > -11.0 && x < -9.5) || (x > 0.0 && x < 1.5) || (x > 9.5 && x < 11.0)
                     : (x > -16.0 && x < -14.5) || (x > -5.0 && x < -3.5) || (x > 4.0 && x < 5.5) ||
                           (x > 14.0 && x < 15.5);
      EXPECT_TRUE(in_door) << "crosses y = " << wall << " at x = " << x;
    }
  }
  EXPECT_GE(crossings, 2);
}

}  // namespace
}  // namespace sar::mapping
