// Ground-truth free space (reachable from the start) and coverage of a costmap over it.
#include "engine/mapping/ground_truth.h"

#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"
#include "tests/unit/mapping/scan_fixture.h"

namespace sar::mapping {
namespace {

using test::box;

// Two 4.9 x 4 m rooms side by side, split by a wall with no door; the start is in the west room.
// Inner faces: x = 0, 4.9 | 5.1, 10 and y = 0, 4, all on 0.05 m cell edges from bounds.min().
const std::string kTwoRooms = R"(
name: two_rooms
walls:
  - {name: south, center: [5.0, -0.1], size: [10.4, 0.2], height: 1.0}
  - {name: north, center: [5.0, 4.1], size: [10.4, 0.2], height: 1.0}
  - {name: west, center: [-0.1, 2.0], size: [0.2, 4.4], height: 1.0}
  - {name: east, center: [10.1, 2.0], size: [0.2, 4.4], height: 1.0}
  - {name: middle, center: [5.0, 2.0], size: [0.2, 4.0], height: 1.0}
start: {x: 2.0, y: 2.0, yaw: 0.0}
)";

bool free_at(const GroundTruth& truth, const Costmap& map, double x, double y) {
  const auto cell = map.world_to_cell({x, y});
  EXPECT_TRUE(cell) << x << ", " << y;
  return cell && truth.is_free(cell->x(), cell->y());
}

TEST(GroundTruth, TwoRoomWorldExcludesTheUnreachableRoom) {
  const world::World w = world::parse_world(kTwoRooms, "two_rooms.yaml");
  const Costmap map(w, MappingConfig{});
  const GroundTruth truth(w, map);
  EXPECT_EQ(truth.free_cells(), 98 * 80);  // the west room only
  EXPECT_NEAR(truth.free_area(), 4.9 * 4.0, 1e-9);
  EXPECT_TRUE(free_at(truth, map, 0.01, 0.01));
  EXPECT_TRUE(free_at(truth, map, 4.89, 3.99));
  EXPECT_FALSE(free_at(truth, map, 4.95, 2.0));  // inside the middle wall
  EXPECT_FALSE(free_at(truth, map, 7.0, 2.0));   // the closed-off east room
  EXPECT_FALSE(free_at(truth, map, -0.1, 2.0));  // inside the west wall
}

TEST(GroundTruth, PaperRoomFreeSpaceIsTheRoomLessTheBox) {
  const Costmap map(test::paper_room(), MappingConfig{});
  const GroundTruth truth(test::paper_room(), map);
  EXPECT_EQ(truth.free_cells(), 200 * 200 - 40 * 40);
  EXPECT_FALSE(free_at(truth, map, 0.0, 0.0));
  EXPECT_TRUE(free_at(truth, map, 1.03, 0.0));
}

TEST(GroundTruth, StartOffTheGridGivesNoFreeSpace) {
  const GroundTruth truth(test::paper_room(),
                          GridGeometry::spanning(box(1.0, 1.0, 2.0, 2.0), 0.05));
  EXPECT_EQ(truth.free_cells(), 0);
}

TEST(Coverage, OfAnEmptyMapIsZero) {
  const Costmap map(test::paper_room(), MappingConfig{});
  EXPECT_EQ(GroundTruth(test::paper_room(), map).coverage(map), 0.0);
}

TEST(Coverage, OfAFullyKnownMapIsOne) {
  Costmap map(test::paper_room(), MappingConfig{});
  const GroundTruth truth(test::paper_room(), map);
  test::fill(map, test::paper_room().bounds, Costmap::kFree);
  EXPECT_EQ(truth.coverage(map), 1.0);
  test::fill(map, test::paper_room().bounds, Costmap::kLethal);  // lethal counts as known
  EXPECT_EQ(truth.coverage(map), 1.0);
}

TEST(Coverage, CountsOnlyCellsInsideTheFreeSpace) {
  const world::World w = world::parse_world(kTwoRooms, "two_rooms.yaml");
  Costmap map(w, MappingConfig{});
  const GroundTruth truth(w, map);
  test::fill(map, box(4.9, -0.2, 10.2, 4.2), Costmap::kFree);  // middle wall and the east room
  EXPECT_EQ(truth.coverage(map), 0.0);
  test::fill(map, box(0.0, 0.0, 2.45, 4.0), Costmap::kLethal);  // the west half of the west room
  EXPECT_DOUBLE_EQ(truth.coverage(map), 0.5);
  EXPECT_EQ(truth.known_free_cells(map), 49 * 80);
}

// Coverage follows the map's change journal; it must equal a full recount after every change:
// random scans, footprints, cells set back to unknown, resets, an assigned map, and a second map
// asked about in between (which the count must not mix up with the first).
TEST(GroundTruth, IncrementalCoverageEqualsAFullRecountOverRandomScansAndResets) {
  const world::World& room = test::paper_room();
  Costmap map(room, MappingConfig{});
  Costmap other(room, MappingConfig{});
  const GroundTruth truth(room, map);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> cx(0, map.width() - 1), cy(0, map.height() - 1);
  for (int k = 0; k < 500; ++k) {
    const double event = unit(rng);
    if (event < 0.03) {
      map.reset();
    } else if (event < 0.05) {
      map.assign(other.cells());
    } else if (event < 0.15) {
      for (int i = 0; i < 100; ++i) map.set(cx(rng), cy(rng), Costmap::kUnknown);
    } else if (event < 0.2) {
      for (int i = 0; i < 100; ++i) map.set(cx(rng), cy(rng), Costmap::kLethal);
    }
    const Eigen::Vector2d at(-5.2 + 10.4 * unit(rng), -5.2 + 10.4 * unit(rng));
    std::vector<std::pair<double, float>> b;
    for (int i = 0; i < 80; ++i)
      b.emplace_back(-0.5 + i / 80.0,
                     i % 7 == 0 ? test::kNoReturn : static_cast<float>(6.0 * unit(rng)));
    map.update(at, 2.0 * sar::kPi * unit(rng), test::beams(b, 4.5));
    map.clear_footprint(at, 0.18);
    if (k % 4 == 0) {
      other.update(at, 0.0, test::beams(b, 4.5));
      ASSERT_EQ(truth.known_free_cells(other), truth.count_known_free_cells(other)) << k;
    }
    ASSERT_EQ(truth.known_free_cells(map), truth.count_known_free_cells(map)) << "step " << k;
    ASSERT_EQ(truth.coverage(map),
              static_cast<double>(truth.count_known_free_cells(map)) / truth.free_cells());
  }
  EXPECT_GT(truth.coverage(map), 0.0);
}

}  // namespace
}  // namespace sar::mapping
