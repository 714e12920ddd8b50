// The exploration deltas between steps (state indices 40-41, docs/architecture.md §6) on a
// hand-worked example.
#include "engine/mapping/exploration_tracker.h"

#include <random>
#include <vector>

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

/// The tracker as first written: a full copy of the map at every update, the grid read on it.
class FullCopyTracker {
 public:
  explicit FullCopyTracker(const MappingConfig& config) : grid_(config) {}
  void reset() { has_previous_ = false; }
  ExplorationStep update(const Costmap& map, const Eigen::AlignedBox2d& bounds,
                         const Eigen::Vector2d& robot) {
    ExplorationStep step;
    step.state = grid_.compute(map, bounds, robot);
    if (has_previous_) {
      const ExplorationGridState before =
          grid_.compute(map.geometry(), previous_.data(), bounds, robot);
      step.exploring_decrease =
          (before.exploring_unknown_area - step.state.exploring_unknown_area) / grid_.cell_area();
      step.sensing_increase =
          (before.sensing_unknown_area - previous_state_.sensing_unknown_area) / grid_.cell_area();
    }
    previous_.assign(map.data(), map.data() + map.geometry().cells());
    previous_state_ = step.state;
    has_previous_ = true;
    return step;
  }

 private:
  ExplorationGrid grid_;
  std::vector<std::uint8_t> previous_;
  ExplorationGridState previous_state_;
  bool has_previous_ = false;
};

void expect_same(const ExplorationStep& a, const ExplorationStep& b, int k) {
  EXPECT_EQ(a.exploring_decrease, b.exploring_decrease) << "update " << k;
  EXPECT_EQ(a.sensing_increase, b.sensing_increase) << "update " << k;
  EXPECT_EQ(a.state.exploring_unknown_area, b.state.exploring_unknown_area) << "update " << k;
  EXPECT_EQ(a.state.sensing_unknown_area, b.state.sensing_unknown_area) << "update " << k;
  EXPECT_EQ(a.state.exploring, b.state.exploring) << "update " << k;
  EXPECT_EQ(a.state.sensing, b.state.sensing) << "update " << k;
}

// The tracker follows the map through its change journal; it must give exactly what a full copy
// of the map at every update gives, whatever happens between updates: random scans from random
// walks and jumps, footprints, cells set back to unknown, map resets with and without a tracker
// reset, a map assigned, and the map swapped for another one on the same grid.
TEST(ExplorationTracker, EqualsAFullCopyReferenceOverRandomScansAndResets) {
  const Eigen::AlignedBox2d bounds = box(-12.0, -8.0, 12.0, 8.0);
  Costmap map(bounds, 0.1);
  Costmap other(bounds, 0.1);
  ExplorationTracker tracker{MappingConfig{}};
  FullCopyTracker reference{MappingConfig{}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0), angle(-sar::kPi, sar::kPi);
  std::uniform_int_distribution<int> cx(0, map.width() - 1), cy(0, map.height() - 1);
  Eigen::Vector2d robot(0.0, 0.0);
  for (int k = 0; k < 600; ++k) {
    const double event = unit(rng);
    if (event < 0.02) {
      map.reset();
      tracker.reset();
      reference.reset();
    } else if (event < 0.04) {
      map.reset();  // the tracker keeps its memory: the deltas see a map that lost knowledge
    } else if (event < 0.05) {
      map.assign(other.cells());
    } else if (event < 0.06) {
      std::swap(map, other);
    } else if (event < 0.15) {
      for (int i = 0; i < 50; ++i) map.set(cx(rng), cy(rng), Costmap::kUnknown);
    } else if (event < 0.25) {
      robot = {-13.0 + 26.0 * unit(rng), -9.0 + 18.0 * unit(rng)};  // a jump, maybe off the map
    } else {
      robot += 0.5 * Eigen::Vector2d(unit(rng) - 0.5, unit(rng) - 0.5);
    }
    std::vector<std::pair<double, float>> b;
    for (int i = 0; i < 64; ++i)
      b.emplace_back(-0.5 + i / 64.0,
                     i % 11 == 0 ? test::kNoReturn : static_cast<float>(6.0 * unit(rng)));
    map.update(robot, angle(rng), test::beams(b, 5.0));
    map.clear_footprint(robot, 0.18);
    if (k % 5 == 0) other.update(robot, angle(rng), test::beams(b, 5.0));
    expect_same(tracker.update(map, bounds, robot), reference.update(map, bounds, robot), k);
  }
}

}  // namespace
}  // namespace sar::mapping
