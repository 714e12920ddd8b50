// sim::Robot in free space: actions land on target, the pose comes from Simbody, sensor frames
// arrive on schedule and the base does not slip sideways. (What an action costs in wall time:
// BM_RobotForward and BM_RobotTurn in tests/bench/sim_bench.cpp.)
#include "engine/sim/robot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "tests/unit/sim/robot_fixture.h"

namespace sar::sim {
namespace {

using test::across;
using test::along;
using test::deg;
using test::free_start_poses;
using test::paper_room;

TEST(Robot, ForwardLandsWithinTwoCentimetres) {
  // From several poses, each forward once from rest and once more right after a turn.
  Robot robot(paper_room(), Config{});
  std::vector<double> errors;
  for (const Pose2& start : free_start_poses()) {
    robot.reset(start);
    for (Action a : {Action::Forward, Action::L30, Action::Forward, Action::R60}) {
      const Pose2 from = robot.pose();
      const ActionResult r = robot.execute(a);
      if (a != Action::Forward) continue;
      EXPECT_FALSE(r.timed_out);
      EXPECT_FALSE(r.bumped.any());
      const double err = std::abs(along(from, r.end_pose, from.yaw) - 0.5);
      EXPECT_LT(err, 0.02);
      EXPECT_LT(std::abs(across(from, r.end_pose, from.yaw)), 1e-3);
      EXPECT_NEAR(r.distance, 0.5, 0.02);
      errors.push_back(err);
    }
  }
  std::sort(errors.begin(), errors.end());
  std::printf("[ forward ] error worst %.3f mm, median %.3f mm\n", 1e3 * errors.back(),
              1e3 * errors[errors.size() / 2]);
}

TEST(Robot, EveryIntegratorDrivesTheActionsToTheirTargets) {
  // sim.integrator picks Simbody's integrator; each must land a forward and a turn (and they are
  // really different integrators: their end poses are not all bit-equal).
  std::vector<Pose2> ends;
  for (const char* name : kSimIntegrators) {
    Config c;
    c.sim.integrator = name;
    Robot robot(paper_room(), c);
    const Pose2 start = free_start_poses().front();
    robot.reset(start);
    const ActionResult f = robot.execute(Action::Forward);
    EXPECT_NEAR(along(start, f.end_pose, start.yaw), 0.5, 0.02) << name;
    const ActionResult t = robot.execute(Action::L30);
    EXPECT_NEAR(wrap_angle(t.end_pose.yaw - f.end_pose.yaw), deg(30), deg(2)) << name;
    ends.push_back(t.end_pose);
  }
  EXPECT_TRUE(std::any_of(ends.begin(), ends.end(), [&](const Pose2& p) {
    return p.x != ends.front().x || p.y != ends.front().y || p.yaw != ends.front().yaw;
  }));
}

TEST(Robot, ForwardHoldsTheStartHeadingAgainstADisturbance) {
  // The base is still spinning left when the action starts: the controller turns it back onto
  // the start heading and steers back onto the start line.
  Robot robot(paper_room(), Config{});
  robot.reset({-3.0, -2.0, deg(20)});
  robot.drive(0.0, 1.0, 0.3);
  const Pose2 from = robot.pose();
  ASSERT_GT(robot.velocity().z(), 0.9);
  const ActionResult r = robot.execute(Action::Forward);
  EXPECT_FALSE(r.timed_out);
  EXPECT_NEAR(along(from, r.end_pose, from.yaw), 0.5, 0.02);
  EXPECT_LT(std::abs(across(from, r.end_pose, from.yaw)), 0.01);
  EXPECT_NEAR(wrap_angle(r.end_pose.yaw - from.yaw), 0.0, deg(1));
  std::printf("[ forward ] after a 1 rad/s disturbance: %.2f mm along, %.2f mm across, %.3f deg\n",
              1e3 * (along(from, r.end_pose, from.yaw) - 0.5),
              1e3 * across(from, r.end_pose, from.yaw),
              wrap_angle(r.end_pose.yaw - from.yaw) * 180.0 / kPi);
}

TEST(Robot, EveryTurnLandsWithinTwoDegreesOnTheSpot) {
  Robot robot(paper_room(), Config{});
  const Action turns[] = {Action::L15, Action::L30, Action::L60, Action::R15,
                          Action::R30, Action::R60, Action::L90, Action::R90};
  double worst = 0.0, worst_drift = 0.0;
  for (const Pose2& start : free_start_poses()) {
    robot.reset(start);
    for (Action a : turns) {
      const Pose2 before = robot.pose();
      const ActionResult r = robot.execute(a);
      const double want = action_target(a, 0.5).angle;
      const double err = std::abs(r.turned - want);
      EXPECT_LT(err, deg(2)) << action_name(a);
      EXPECT_LT(std::abs(wrap_angle(r.end_pose.yaw - before.yaw - want)), deg(2));
      EXPECT_FALSE(r.timed_out);
      worst = std::max(worst, err);
      worst_drift =
          std::max(worst_drift, std::hypot(r.end_pose.x - before.x, r.end_pose.y - before.y));
    }
  }
  EXPECT_LT(worst_drift, 2e-3);
  std::printf("[ turns ] error worst %.4f deg, centre drift worst %.3f mm\n", worst * 180 / kPi,
              1e3 * worst_drift);
}

TEST(Robot, ResetPutsTheBaseExactlyAtRestAndOnlyPhysicsMovesIt) {
  Robot robot(paper_room(), Config{});
  const Pose2 start{-2.0, 2.5, deg(70)};
  robot.reset(start);
  EXPECT_EQ(robot.pose().x, start.x);
  EXPECT_EQ(robot.pose().y, start.y);
  EXPECT_EQ(robot.pose().yaw, start.yaw);
  EXPECT_EQ(robot.time(), 0.0);
  EXPECT_EQ(robot.velocity().norm(), 0.0);
  EXPECT_EQ(robot.contact_force().norm(), 0.0);

  // No command, no motion.
  robot.drive(0.0, 0.0, 1.0);
  EXPECT_NEAR(robot.time(), 1.0, 1e-12);
  EXPECT_NEAR(robot.pose().x, start.x, 1e-12);
  EXPECT_NEAR(robot.pose().y, start.y, 1e-12);

  // A held command accelerates the mass through the drive's servo lag, then cruises.
  robot.drive(0.2, 0.0, 1.0);
  EXPECT_NEAR(robot.velocity().x(), 0.2, 1e-3);
  const double travelled = along(start, robot.pose(), start.yaw);
  EXPECT_GT(travelled, 0.17);
  EXPECT_LT(travelled, 0.2);
}

TEST(Robot, SensorCallbackFiresEverySensorPeriodAndAtTheEnd) {
  const Config config;
  Robot robot(paper_room(), config);
  robot.reset({-3.0, -3.0, 0.0});
  robot.drive(0.0, 0.0, 0.25);  // the action starts off the sensor grid of absolute time
  const double t0 = robot.time();
  std::vector<double> times;
  std::vector<Pose2> poses;
  const ActionResult r = robot.execute(Action::Forward, [&](const Pose2& p, double t) {
    times.push_back(t);
    poses.push_back(p);
  });
  const double period = config.sim.sensor_period;
  const auto periodic = static_cast<std::size_t>(std::floor((r.sim_time - 1e-9) / period));
  std::printf("[ sensor ] forward took %.3f s sim (nominal %.3f s): %zu frames\n", r.sim_time,
              config.sim.forward_distance / config.robot.forward_speed, times.size());
  ASSERT_EQ(times.size(), periodic + 1);
  EXPECT_GE(times.size(), 3u);
  for (std::size_t i = 0; i + 1 < times.size(); ++i)
    EXPECT_NEAR(times[i], t0 + static_cast<double>(i + 1) * period, 1e-9);
  EXPECT_NEAR(times.back(), t0 + r.sim_time, 1e-12);
  EXPECT_EQ(poses.back().x, r.end_pose.x);
  // Frames see the base move monotonically along the start heading.
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) EXPECT_LT(poses[i].x, poses[i + 1].x);
}

TEST(Robot, DoesNotSlipSidewaysAfterATurnThenForward) {
  Robot robot(paper_room(), Config{});
  robot.reset({-3.0, 2.0, deg(10)});
  robot.execute(Action::L60);
  const Pose2 start = robot.pose();
  double worst_lateral_speed = 0.0, worst_offset = 0.0;
  const ActionResult r = robot.execute(Action::Forward, [&](const Pose2& p, double) {
    worst_lateral_speed = std::max(worst_lateral_speed, std::abs(robot.velocity().y()));
    worst_offset = std::max(worst_offset, std::abs(across(start, p, start.yaw)));
  });
  EXPECT_LT(worst_lateral_speed, 1e-4);
  EXPECT_LT(worst_offset, 1e-4);
  EXPECT_NEAR(r.end_pose.yaw, start.yaw, deg(0.1));

  // On an arc the wheels hold the centripetal force with hardly any side slip.
  robot.drive(0.3, 0.5, 1.0);
  EXPECT_LT(std::abs(robot.velocity().y()), 5e-3);
  EXPECT_NEAR(robot.velocity().x(), 0.3, 1e-2);
  EXPECT_NEAR(robot.velocity().z(), 0.5, 1e-2);
}

}  // namespace
}  // namespace sar::sim
