// sim::Robot when the physics diverges: Simbody's own failure and a base that tunnels into a wall
// both come out as PhysicsDiverged (a sar error, not an abort), and reset() makes the robot good
// again.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "engine/sim/robot.h"
#include "tests/unit/sim/robot_fixture.h"

namespace sar::sim {
namespace {

using test::paper_room;

// 0.6 m in front of the east wall's inner face, facing it.
const Pose2 kFacingEastWall{4.4, 2.5, 0.0};

/// Drives forward into the wall until the physics diverges; its message, or "" if it never does.
std::string divergence_driving_into_the_wall(Robot& robot) {
  robot.reset(kFacingEastWall);
  try {
    for (int i = 0; i < 8; ++i) robot.execute(Action::Forward);
  } catch (const PhysicsDiverged& e) {
    return e.what();
  }
  return "";
}

TEST(RobotDivergence, AContactSimbodyCannotIntegrateIsPhysicsDivergedNotAnAbort) {
  // A Hunt-Crossley dissipation of 1e18 s/m makes RK3 shrink its step to nothing on contact:
  // Simbody throws Integrator::StepFailed ("Unable to advance time past ...").
  Config config;
  config.sim.contact_dissipation = 1e18;
  Robot robot(paper_room(), config);
  const std::string message = divergence_driving_into_the_wall(robot);
  ASSERT_FALSE(message.empty()) << "the physics never diverged: the test shows nothing";
  std::printf("[ message ] %s\n", message.c_str());
  EXPECT_EQ(message.rfind("physics diverged at t = ", 0), 0U) << message;
  EXPECT_NE(message.find("Simbody: "), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;

  // reset() makes it a working robot again: a forward in open floor lands as usual.
  robot.reset({-3.0, -3.0, 0.0});
  const ActionResult r = robot.execute(Action::Forward);
  EXPECT_NEAR(r.end_pose.x, -2.5, 0.02);
  EXPECT_FALSE(r.bumped.any());
}

TEST(RobotDivergence, ABaseThatTunnelsIntoAWallIsPhysicsDiverged) {
  // A wall soft enough to push back less than the bumper force until the base is half inside.
  Config config;
  config.sim.contact_stiffness = 1.0;
  Robot robot(paper_room(), config);
  const std::string message = divergence_driving_into_the_wall(robot);
  ASSERT_FALSE(message.empty()) << "the base never tunnelled: the test shows nothing";
  EXPECT_NE(message.find("inside an obstacle"), std::string::npos) << message;
}

TEST(RobotDivergence, TheDefaultsDriveIntoTheSameWallWithoutDiverging) {
  Robot robot(paper_room(), Config{});
  EXPECT_EQ(divergence_driving_into_the_wall(robot), "");
}

}  // namespace
}  // namespace sar::sim
