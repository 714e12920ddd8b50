// sim::Robot::state() / restore(): a robot rebuilt from a saved state moves on bit for bit, in
// free space and against a wall, and a state that cannot be one is refused.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/sim/robot.h"
#include "tests/unit/sim/robot_fixture.h"

namespace sar::sim {
namespace {

using test::deg;
using test::paper_room;

// (C++17: these tests compile with Simbody, so no std::bit_cast.)
std::uint64_t bits_of(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// Everything an action reports, as bits, so that "equal" means bit for bit.
std::vector<std::uint64_t> trace(Robot& robot, const std::vector<Action>& actions) {
  std::vector<std::uint64_t> bits;
  for (Action a : actions) {
    const ActionResult r = robot.execute(a, [&](const Pose2& p, double t) {
      for (double v : {p.x, p.y, p.yaw, t}) bits.push_back(bits_of(v));
    });
    for (double v : {r.end_pose.x, r.end_pose.y, r.end_pose.yaw, r.sim_time, r.distance, r.turned})
      bits.push_back(bits_of(v));
    bits.push_back((r.bumped.left ? 1U : 0U) | (r.bumped.front ? 2U : 0U) |
                   (r.bumped.right ? 4U : 0U) | (r.timed_out ? 8U : 0U));
  }
  return bits;
}

// Facing the east wall 1.1 m away: the third forward ends on the bumper, the turns start in
// contact.
const Pose2 kNearEastWall{3.7, 0.3, deg(10)};
const std::vector<Action> kBefore{Action::Forward, Action::L30, Action::Forward, Action::Forward};
const std::vector<Action> kAfter{Action::Forward, Action::R60, Action::Forward, Action::L90,
                                 Action::Forward, Action::R30, Action::Forward};

TEST(RobotState, ARobotRestoredFromAStateMovesOnBitForBit) {
  Robot original(paper_room(), Config{});
  original.reset(kNearEastWall);
  trace(original, kBefore);
  const RobotState saved = original.state();
  const std::vector<std::uint64_t> expected = trace(original, kAfter);

  Robot restored(paper_room(), Config{});
  restored.reset({-3.0, -3.0, 0.0});
  restored.execute(Action::L90);  // a different history: nothing of it may leak through
  restored.restore(saved);
  EXPECT_EQ(trace(restored, kAfter), expected);
}

TEST(RobotState, TheRunsTouchAWallSoContactIsCovered) {
  Robot robot(paper_room(), Config{});
  robot.reset(kNearEastWall);
  bool bumped = false;
  for (Action a : kBefore) bumped = robot.execute(a).bumped.any() || bumped;
  for (Action a : kAfter) bumped = robot.execute(a).bumped.any() || bumped;
  EXPECT_TRUE(bumped);
}

TEST(RobotState, ResetAfterARestoreStartsLikeAFreshRobot) {
  // restore() hands the integrator a first step; reset() must take it back.
  Robot fresh(paper_room(), Config{});
  fresh.reset(kNearEastWall);
  const std::vector<std::uint64_t> expected = trace(fresh, kAfter);

  Robot reused(paper_room(), Config{});
  reused.reset(kNearEastWall);
  trace(reused, kBefore);
  RobotState odd = reused.state();
  odd.step_size = 1e-4;
  reused.restore(odd);
  reused.reset(kNearEastWall);
  EXPECT_EQ(trace(reused, kAfter), expected);
}

TEST(RobotState, AStateThatCannotBeOneIsRefusedAndChangesNothing) {
  Robot robot(paper_room(), Config{});
  robot.reset(kNearEastWall);
  const RobotState good = robot.state();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<RobotState> bad(5, good);
  bad[0].q[1] = nan;
  bad[1].u[2] = std::numeric_limits<double>::infinity();
  bad[2].command.v1 = nan;
  bad[3].step_size = 0.0;
  bad[4].time = -1.0;
  for (const RobotState& s : bad) EXPECT_THROW(robot.restore(s), Error);
  EXPECT_EQ(robot.pose().x, kNearEastWall.x);
  EXPECT_EQ(robot.time(), 0.0);
}

}  // namespace
}  // namespace sar::sim
