// The 5 x 5 exploration grid: exact fractions, cells outside the world, ring order.
#include "engine/mapping/exploration_grid.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "tests/unit/mapping/scan_fixture.h"

namespace sar::mapping {
namespace {

using test::box;

// 0.5 m map cells: each 2 m grid cell holds 4 x 4 of them when the robot sits on a whole metre.
Costmap open_map() { return Costmap(box(-10.0, -10.0, 10.0, 10.0), 0.5); }

const ExplorationGrid kGrid{MappingConfig{}};
const Eigen::AlignedBox2d kOpen = box(-10.0, -10.0, 10.0, 10.0);

TEST(ExplorationGrid, AllUnknownReadsOneEverywhere) {
  const ExplorationGridState s = kGrid.compute(open_map(), kOpen, {0.0, 0.0});
  for (const double f : s.exploring) EXPECT_EQ(f, 1.0);
  for (const double f : s.sensing) EXPECT_EQ(f, 1.0);
  EXPECT_DOUBLE_EQ(s.exploring_unknown_area, 8 * 4.0);
  EXPECT_DOUBLE_EQ(s.sensing_unknown_area, 16 * 4.0);
}

TEST(ExplorationGrid, FractionsOnAHandBuiltMapAreExact) {
  Costmap map = open_map();
  test::fill(map, box(-3.0, 1.0, -1.0, 3.0), Costmap::kFree);    // exploring 0 (NW): all known
  test::fill(map, box(-1.0, 1.0, 0.0, 3.0), Costmap::kFree);     // exploring 1 (N): west half
  test::fill(map, box(-5.0, 4.0, -3.0, 5.0), Costmap::kLethal);  // sensing 0 (NW): top half
  test::fill(map, box(-5.0, 3.0, -4.5, 3.5), Costmap::kFree);    // ... and 1 of its 16 cells
  const ExplorationGridState s = kGrid.compute(map, kOpen, {0.0, 0.0});
  EXPECT_EQ(s.exploring[0], 0.0);
  EXPECT_EQ(s.exploring[1], 0.5);
  for (std::size_t i = 2; i < 8; ++i) EXPECT_EQ(s.exploring[i], 1.0) << i;
  EXPECT_EQ(s.sensing[0], 7.0 / 16.0);
  for (std::size_t i = 1; i < 16; ++i) EXPECT_EQ(s.sensing[i], 1.0) << i;
  EXPECT_DOUBLE_EQ(s.exploring_unknown_area, 0.0 + 2.0 + 6 * 4.0);
  EXPECT_DOUBLE_EQ(s.sensing_unknown_area, 7 * 0.25 + 15 * 4.0);
}

TEST(ExplorationGrid, CellsOutsideTheWorldDoNotCountAsUnexplored) {
  // An 8 x 8 m world; the robot 1.5 m from its west edge, so the grid's two western columns
  // hang out: column 0 (x in [-7.5, -5.5]) wholly, column 1 (x in [-5.5, -3.5]) but 0.5 m of it.
  const Eigen::AlignedBox2d world = box(-4.0, -4.0, 4.0, 4.0);
  Costmap map(world, 0.5);
  const Eigen::Vector2d robot(-2.5, 0.0);
  ExplorationGridState s = kGrid.compute(map, world, robot);
  for (const std::size_t i : {0u, 5u, 7u, 9u, 11u}) EXPECT_EQ(s.sensing[i], 0.0) << i;  // column 0
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(s.exploring[i], 1.0) << i;
  for (const std::size_t i : {1u, 2u, 3u, 4u, 6u, 8u, 10u, 12u, 13u, 14u, 15u})
    EXPECT_EQ(s.sensing[i], 1.0) << i;
  // Inside the world: x in [-4, 2.5] (13 map columns) by y in [-4, 4] (16 rows) = 208 cells; the
  // inner 3 x 3 holds 9 x 12 = 108 of them, 16 of those in the centre cell.
  EXPECT_DOUBLE_EQ(s.exploring_unknown_area, (108 - 16) * 0.25);
  EXPECT_DOUBLE_EQ(s.sensing_unknown_area, (208 - 108) * 0.25);

  // Sensing 1 (row 0, column 1) holds 1 x 2 map cells inside the world: knowing one halves it.
  map.set(0, 14, Costmap::kFree);  // centre (-3.75, 3.25)
  s = kGrid.compute(map, world, robot);
  EXPECT_EQ(s.sensing[1], 0.5);
}

TEST(ExplorationGrid, GridCellWhollyOffTheMapReadsZero) {
  const Costmap map = open_map();
  const ExplorationGridState s = kGrid.compute(map, kOpen, {-9.5, 0.0});
  for (const std::size_t i : {0u, 5u, 7u, 9u, 11u, 1u, 12u}) EXPECT_EQ(s.sensing[i], 0.0) << i;
  EXPECT_EQ(s.exploring[0], 0.0);
  EXPECT_EQ(s.exploring[3], 0.0);
  EXPECT_EQ(s.exploring[5], 0.0);
  EXPECT_EQ(s.exploring[1], 1.0);
}

TEST(ExplorationGrid, RingsAreOrderedRowMajorFromTheNorthWest) {
  constexpr int kNot = -1;
  constexpr int kExploringIndex[5][5] = {{kNot, kNot, kNot, kNot, kNot},
                                         {kNot, 0, 1, 2, kNot},
                                         {kNot, 3, kNot, 4, kNot},
                                         {kNot, 5, 6, 7, kNot},
                                         {kNot, kNot, kNot, kNot, kNot}};
  constexpr int kSensingIndex[5][5] = {{0, 1, 2, 3, 4},
                                       {5, kNot, kNot, kNot, 6},
                                       {7, kNot, kNot, kNot, 8},
                                       {9, kNot, kNot, kNot, 10},
                                       {11, 12, 13, 14, 15}};
  const Eigen::Vector2d robot(1.0, -1.0);
  for (int row = 0; row < 5; ++row) {
    for (int col = 0; col < 5; ++col) {
      Costmap map = open_map();
      test::fill(map, kGrid.cell_box(robot, {row, col}), Costmap::kFree);
      const ExplorationGridState s = kGrid.compute(map, kOpen, robot);
      for (int i = 0; i < 8; ++i)
        EXPECT_EQ(s.exploring[static_cast<std::size_t>(i)],
                  i == kExploringIndex[row][col] ? 0.0 : 1.0)
            << "known cell (" << row << ", " << col << "), exploring " << i;
      for (int i = 0; i < 16; ++i)
        EXPECT_EQ(s.sensing[static_cast<std::size_t>(i)], i == kSensingIndex[row][col] ? 0.0 : 1.0)
            << "known cell (" << row << ", " << col << "), sensing " << i;
    }
  }
}

TEST(ExplorationGrid, CellBoxesAreNamedFromTheNorthWest) {
  const Eigen::AlignedBox2d nw = kGrid.cell_box({0.0, 0.0}, {0, 0});
  EXPECT_EQ(nw.min(), Eigen::Vector2d(-5.0, 3.0));
  EXPECT_EQ(nw.max(), Eigen::Vector2d(-3.0, 5.0));
  const Eigen::AlignedBox2d centre = kGrid.cell_box({0.5, 0.5}, {2, 2});
  EXPECT_EQ(centre.center(), Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(kGrid.cell_area(), 4.0);
}

TEST(ExplorationGrid, RefusesAGridOtherThanFiveByFive) {
  MappingConfig config;
  config.grid_cells = 3;
  EXPECT_THROW(ExplorationGrid{config}, Error);
}

}  // namespace
}  // namespace sar::mapping
