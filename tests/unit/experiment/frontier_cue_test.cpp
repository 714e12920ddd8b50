// FrontierCue: the way to the nearest frontier through the known free space, on hand-made maps.
#include "engine/experiment/frontier_cue.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/experiment/episode_runner.h"
#include "engine/experiment/state_encoder.h"
#include "tests/unit/experiment/episode_fixture.h"

namespace sar::experiment {
namespace {

using mapping::Costmap;

/// A 10 x 6 m map at 0.05 m: everything Free inside, a Lethal border, unknown nowhere yet.
Costmap known_box() {
  Costmap m(Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 6)), 0.05);
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) {
      const bool border = x == 0 || y == 0 || x == m.width() - 1 || y == m.height() - 1;
      m.set(x, y, border ? Costmap::kLethal : Costmap::kFree);
    }
  return m;
}

void fill(Costmap& m, int x0, int y0, int x1, int y1, std::uint8_t v) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) m.set(x, y, v);
}

TEST(FrontierCue, FindsNothingInAFullyKnownRoom) {
  const Costmap m = known_box();
  FrontierCue cue(m.geometry());
  const CueReading r = cue.read(m, {2.0, 3.0, 0.0});
  EXPECT_FALSE(r.found);
  const auto in = FrontierCue::inputs(r, cue.params());
  EXPECT_EQ(in[0], 0.0);
  EXPECT_EQ(in[1], 0.0);
  EXPECT_EQ(in[2], 1.0);
}

TEST(FrontierCue, PointsStraightAtAnUnknownRegionAhead) {
  Costmap m = known_box();
  fill(m, 140, 50, 190, 70, Costmap::kUnknown);  // x 7..9.5 m, y 2.5..3.5 m
  FrontierCue cue(m.geometry());
  const CueReading r = cue.read(m, {2.0, 3.0, 0.0});  // facing east, toward it
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.bearing, 0.0, 0.06);
  EXPECT_NEAR(r.distance, 5.0, 0.1);  // from x = 2 to the free cell west of x = 7
  const auto in = FrontierCue::inputs(r, cue.params());
  EXPECT_NEAR(in[0], 0.0, 0.06);
  EXPECT_NEAR(in[1], 1.0, 0.01);
  EXPECT_NEAR(in[2], 5.0 / cue.params().max_distance, 0.01);
  // Facing north, the same frontier lies to the right.
  const CueReading north = cue.read(m, {2.0, 3.0, kPi / 2});
  ASSERT_TRUE(north.found);
  EXPECT_NEAR(north.bearing, -kPi / 2, 0.06);
}

TEST(FrontierCue, LeadsThroughTheDoorNotThroughTheWall) {
  // A wall at x = 5 m from the south edge to y = 5 m, a 1 m door north of it; the unknown
  // region lies east of the wall, straight east of the robot.
  Costmap m = known_box();
  fill(m, 98, 0, 102, 100, Costmap::kLethal);
  fill(m, 150, 20, 190, 80, Costmap::kUnknown);
  FrontierCue cue(m.geometry());
  const CueReading r = cue.read(m, {3.0, 1.0, 0.0});  // facing east, at the wall's south end
  ASSERT_TRUE(r.found);
  EXPECT_GT(r.bearing, 0.5) << "the waypoint must lead north, toward the door";
  EXPECT_GT(r.distance, 4.0 + 2.0) << "the path goes round the wall";
  EXPECT_LT(r.waypoint.x(), 5.0);
}

TEST(FrontierCue, IgnoresTheUnknownRingRightAroundTheRobot) {
  // Unknown everywhere except a disc of 0.3 m about the robot (what a first step leaves) and a
  // known corridor to the east whose end borders unknown space.
  Costmap m(Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 6)), 0.05);
  m.clear_footprint({2.0, 3.0}, 0.3);
  fill(m, 40, 56, 120, 64, Costmap::kFree);  // x 2..6 m, y 2.8..3.2 m
  FrontierCue cue(m.geometry());
  CueParams p;
  p.robot_radius = 0.05;  // the corridor is narrow: probe close
  FrontierCue narrow(m.geometry(), p);
  const CueReading r = narrow.read(m, {2.0, 3.0, 0.0});
  ASSERT_TRUE(r.found);
  EXPECT_GE((r.frontier - Eigen::Vector2d(2.0, 3.0)).norm(), p.min_distance - 0.05);
}

TEST(FrontierCue, ABlockedStartCanStillLeaveThroughFreeCells) {
  // The robot pressed against the border wall (after a bump): its own cell fails the probes.
  Costmap m = known_box();
  fill(m, 150, 0, 200, 120, Costmap::kUnknown);
  FrontierCue cue(m.geometry());
  const CueReading r = cue.read(m, {2.0, 0.1, 0.0});
  EXPECT_TRUE(r.found);
}

TEST(FrontierCue, TheRunnerEncodesItIntoTheLastThreeInputs) {
  Config c;
  c.learning.frontier_cue = true;
  test::Episode e("rl", 3, c);
  e.runner.reset_episode();
  ASSERT_EQ(e.runner.state().size(), state_inputs(c.learning));
  ASSERT_EQ(state_inputs(c.learning), 55);
  const CueReading& r = e.runner.cue();
  ASSERT_TRUE(r.found) << "the first observation leaves frontiers";
  const auto in = FrontierCue::inputs(r, StateEncoder(test::paper_room(), c).cue_params());
  for (int k = 0; k < 3; ++k) EXPECT_EQ(e.runner.state()[52 + k], in[static_cast<std::size_t>(k)]);
  // A step later the reading follows the new map and pose.
  e.runner.step(1, 0.5);
  EXPECT_EQ(
      e.runner.state()[54],
      FrontierCue::inputs(e.runner.cue(), StateEncoder(test::paper_room(), c).cue_params())[2]);
}

TEST(FrontierCue, OffByDefaultThePaperStateHasNoCue) {
  test::Episode e("rl", 3);
  e.runner.reset_episode();
  EXPECT_EQ(e.runner.state().size(), 52);
  EXPECT_FALSE(e.runner.cue().found);
}

}  // namespace
}  // namespace sar::experiment
