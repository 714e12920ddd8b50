// sim::Robot against obstacles: the base stops in contact, never passes through, and the bumper
// arc that touched is the one pressed, all read from the forces Simbody applied.
#include "engine/sim/robot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "engine/sim/contact_geometry.h"
#include "tests/unit/sim/robot_fixture.h"

namespace sar::sim {
namespace {

using test::deg;
using test::paper_room;

constexpr double kRadius = 0.176;
constexpr double kEastFace = 5.0;  // inner face of the east wall, x = 5 m

// How deep the base at p overlaps the named obstacle of the paper room (0 when clear).
double overlap(const Pose2& p, const std::string& name) {
  const auto& obstacles = paper_room().obstacles;
  const auto it = std::find_if(obstacles.begin(), obstacles.end(),
                               [&](const world::Obstacle& o) { return o.name == name; });
  EXPECT_NE(it, obstacles.end()) << name;
  if (it == obstacles.end()) return 0.0;
  const world::Obstacle& o = *it;
  const Rect2 rect = Rect2::make(o.center.x(), o.center.y(), o.size.x(), o.size.y(), o.yaw);
  const Penetration pen = disc_rect_penetration(rect, p.x, p.y, kRadius);
  return pen.hit ? pen.depth : 0.0;
}

TEST(Robot, DrivingIntoAWallStopsWithTheFrontBumperPressed) {
  Config config;
  config.sim.sensor_period = 0.02;  // a frame every control period: watch the whole impact
  Robot robot(paper_room(), config);
  robot.reset({kEastFace - kRadius - 0.3, 1.5, 0.0});
  double closest = 1e9, resting = 0.0;
  for (int i = 0; i < 3; ++i) {
    const ActionResult r = robot.execute(Action::Forward, [&](const Pose2& p, double) {
      EXPECT_LT(p.x, kEastFace);
      closest = std::min(closest, kEastFace - p.x);
      EXPECT_LT(overlap(p, "east"), 0.01);
    });
    EXPECT_TRUE(r.bumped.front) << "action " << i;
    EXPECT_FALSE(r.bumped.left || r.bumped.right) << "action " << i;
    EXPECT_FALSE(r.timed_out);
    // At rest in contact: the centre about one radius from the face.
    EXPECT_NEAR(kEastFace - r.end_pose.x, kRadius, 3e-3) << "action " << i;
    resting = std::max(resting, std::abs(kEastFace - r.end_pose.x - kRadius));
    EXPECT_NEAR(r.end_pose.y, 1.5, 1e-3);
    EXPECT_NEAR(r.end_pose.yaw, 0.0, 1e-3);
    // The 0.3 m gap, plus at most the impact's compression and release.
    if (i == 0) {
      EXPECT_GT(r.distance, 0.3 - 1e-3);
      EXPECT_LT(r.distance, 0.3 + 0.012);
    } else {
      EXPECT_LT(r.distance, 0.01);
    }
  }
  EXPECT_GT(closest, kRadius - 0.01);
  std::printf(
      "[ wall ] deepest penetration during a 0.3 m/s impact %.2f mm, at rest within"
      " %.2f mm of touching\n",
      1e3 * (kRadius - closest), 1e3 * resting);
}

TEST(Robot, PushingAWallIsHeldByContactForceAndTractionLimit) {
  const Config config;
  Robot robot(paper_room(), config);
  robot.reset({kEastFace - kRadius - 0.05, -1.0, 0.0});
  robot.drive(config.robot.forward_speed, 0.0, 3.0);
  // The wheels slip at traction m g; the wall pushes back with as much, along -x.
  const double traction = config.sim.traction * config.robot.mass * 9.81;
  const Eigen::Vector2d f = robot.contact_force();
  EXPECT_NEAR(f.x(), -traction, 0.5);
  EXPECT_NEAR(f.y(), 0.0, 1e-3);
  EXPECT_TRUE(robot.bumps().front);
  const double depth = kRadius - (kEastFace - robot.pose().x);
  EXPECT_GT(depth, 0.0);
  EXPECT_LT(depth, 5e-3);
  std::printf("[ wall ] held at traction %.1f N: penetration %.2f mm\n", traction, 1e3 * depth);
  // Backing off releases the bumper.
  robot.drive(-0.1, 0.0, 1.0);
  EXPECT_FALSE(robot.bumps().any());
  EXPECT_EQ(robot.contact_force().norm(), 0.0);
}

TEST(Robot, DrivingIntoTheBoxStopsWithoutOverlappingIt) {
  Config config;
  config.sim.sensor_period = 0.02;
  Robot robot(paper_room(), config);
  const world::World& w = paper_room();
  const std::string box = "centre_box";
  // Head on into faces, and diagonally into a corner of the 2 x 2 m centre box.
  const Pose2 starts[] = {
      {1.6, 0.3, deg(180)}, {-1.5, -0.6, 0.0}, {1.55, 1.55, deg(-135)}, {-0.2, -1.5, deg(80)}};
  double deepest = 0.0;
  for (const Pose2& start : starts) {
    robot.reset(start);
    Bumps bumped;
    const auto check = [&](const Pose2& p) {
      EXPECT_FALSE(w.blocked(p.position(), kRadius - 0.01)) << p.x << ", " << p.y;
      deepest = std::max(deepest, overlap(p, box));
    };
    for (int i = 0; i < 3; ++i) {
      const ActionResult r =
          robot.execute(Action::Forward, [&](const Pose2& p, double) { check(p); });
      EXPECT_FALSE(r.timed_out);
      bumped |= r.bumped;
    }
    EXPECT_TRUE(bumped.front) << start.x << ", " << start.y;
    // At rest in contact: the centre within a few mm of one radius from the box.
    EXPECT_TRUE(w.blocked(robot.pose().position(), kRadius + 0.003));
    EXPECT_LT(overlap(robot.pose(), box), 1e-3);
  }
  EXPECT_LT(deepest, 0.01);
  std::printf("[ box ] deepest overlap during the impacts: %.2f mm\n", 1e3 * deepest);
}

TEST(Robot, GlancingHitPressesTheSideBumper) {
  Robot robot(paper_room(), Config{});
  // 25 deg to the north wall (face y = 5), wall on the left: the contact is 65 deg left.
  robot.reset({-3.0, 5.0 - kRadius - 0.12, deg(25)});
  ActionResult r = robot.execute(Action::Forward);
  EXPECT_TRUE(r.bumped.left);
  EXPECT_FALSE(r.bumped.front);
  EXPECT_FALSE(r.bumped.right);
  EXPECT_LT(r.distance, 0.5);
  EXPECT_GT(5.0 - r.end_pose.y, kRadius - 0.01);

  // Mirrored against the south wall: the right arc.
  robot.reset({3.0, -5.0 + kRadius + 0.12, deg(-25)});
  r = robot.execute(Action::Forward);
  EXPECT_TRUE(r.bumped.right);
  EXPECT_FALSE(r.bumped.front);
  EXPECT_FALSE(r.bumped.left);
  EXPECT_GT(r.end_pose.y + 5.0, kRadius - 0.01);
}

TEST(Robot, TurningAwayFromAWallIsNotStoppedByIt) {
  Robot robot(paper_room(), Config{});
  robot.reset({kEastFace - kRadius - 0.1, 2.0, 0.0});
  ASSERT_TRUE(robot.execute(Action::Forward).bumped.front);
  const ActionResult turn = robot.execute(Action::L90);
  EXPECT_FALSE(turn.timed_out);
  EXPECT_NEAR(turn.turned, deg(90), deg(2));
  const ActionResult away = robot.execute(Action::Forward);
  EXPECT_FALSE(away.bumped.any());
  EXPECT_NEAR(away.distance, 0.5, 0.02);
}

TEST(Robot, ACornerPressesBothArcsThatTouch) {
  Robot robot(paper_room(), Config{});
  // Facing the north-east corner: the walls touch at 45 deg left and right of the heading.
  robot.reset({4.5, 4.5, deg(45)});
  const ActionResult r = robot.execute(Action::Forward);
  EXPECT_TRUE(r.bumped.left);
  EXPECT_TRUE(r.bumped.right);
  EXPECT_FALSE(r.bumped.front);
  EXPECT_LT(r.end_pose.x, kEastFace - kRadius + 0.01);
  EXPECT_LT(r.end_pose.y, 5.0 - kRadius + 0.01);
}

}  // namespace
}  // namespace sar::sim
