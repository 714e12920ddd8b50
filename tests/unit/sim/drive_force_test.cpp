// DriveForce on a bare planar base: the servo force and torque it applies for a command, the
// traction limit shared by both wheels, the lateral damping, and the speed it settles at.
#include "engine/sim/drive_force.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/core/pose2.h"
#include "tests/unit/sim/planar_base_fixture.h"

namespace sar::sim {
namespace {

struct DriveBase : test::PlanarBase {
  DriveCommand command;
  DriveParams params;
  /// Attaches the drive (call before start()).
  void attach() { SimTK::Force::Custom(forces, new DriveForce(base, command, params)); }
};

TEST(DriveForce, PushesAlongTheHeadingByMassTimesGainTimesTheSpeedError) {
  DriveBase b;
  b.command.hold(0.2, 0.0);
  b.attach();
  const double yaw = 0.6;
  b.start(1.0, -2.0, yaw);  // at rest: error 0.2 m/s
  const SimTK::SpatialVec f = b.force_on_base();
  const double expected = b.params.mass * b.params.speed_gain * 0.2;  // 24 N, under traction
  EXPECT_NEAR(f[1][0], expected * std::cos(yaw), 1e-9);
  EXPECT_NEAR(f[1][1], expected * std::sin(yaw), 1e-9);
  EXPECT_NEAR(f[0][2], 0.0, 1e-12);
}

TEST(DriveForce, TurnsLeftForAPositiveYawRateWithoutPushing) {
  DriveBase b;
  b.command.hold(0.0, 1.0);
  b.attach();
  b.start(0.0, 0.0, -1.2);
  const SimTK::SpatialVec f = b.force_on_base();
  // Wheel share: torque / wheel_base = 0.093 * 20 / 0.23 = 8.1 N per wheel, under 17.7 N.
  EXPECT_NEAR(f[0][2], b.params.yaw_inertia * b.params.turn_gain * 1.0, 1e-9);
  EXPECT_NEAR(f[1][0], 0.0, 1e-12);
  EXPECT_NEAR(f[1][1], 0.0, 1e-12);
}

TEST(DriveForce, SaturatesBothWheelsTogetherAtTheirTraction) {
  DriveBase b;
  b.command.hold(2.0, 3.0);  // asks for far more than traction allows
  b.attach();
  b.start(0.0, 0.0, 0.0);
  const SimTK::SpatialVec f = b.force_on_base();
  const double force = b.params.mass * b.params.speed_gain * 2.0;
  const double torque = b.params.yaw_inertia * b.params.turn_gain * 3.0;
  const double scale = b.params.max_wheel_force / (0.5 * force + torque / b.params.wheel_base);
  ASSERT_LT(scale, 1.0);
  EXPECT_NEAR(f[1][0], scale * force, 1e-9);
  EXPECT_NEAR(f[0][2], scale * torque, 1e-9);
  // The busier wheel is exactly at its limit: direction kept, magnitude capped.
  EXPECT_NEAR(0.5 * f[1][0] + f[0][2] / b.params.wheel_base, b.params.max_wheel_force, 1e-9);
}

TEST(DriveForce, DampsSidewaysMotionCappedAtBothWheelsTraction) {
  DriveBase b;
  b.command.hold(0.0, 0.0);
  b.attach();
  b.start(0.0, 0.0, kPi / 2, 0.01, 0.0);  // heading north, sliding 1 cm/s east (sideways)
  SimTK::SpatialVec f = b.force_on_base();
  EXPECT_NEAR(f[1][0], -b.params.mass * b.params.lateral_gain * 0.01, 1e-9);
  EXPECT_NEAR(f[1][1], 0.0, 1e-9);

  b.start(0.0, 0.0, kPi / 2, 1.0, 0.0);  // a hard sideways shove: the cap
  f = b.force_on_base();
  EXPECT_NEAR(f[1][0], -2.0 * b.params.max_wheel_force, 1e-9);
}

TEST(DriveForce, TheBaseSettlesAtTheCommandedSpeedAlongItsHeading) {
  DriveBase b;
  b.command.hold(0.3, 0.0);
  b.attach();
  const double yaw = -0.4;
  b.start(0.0, 0.0, yaw);
  b.run(1.0);  // 20 time constants of the servo
  const SimTK::Vec3 v = b.base.getBodyOriginVelocity(b.state);
  EXPECT_NEAR(v[0], 0.3 * std::cos(yaw), 1e-4);
  EXPECT_NEAR(v[1], 0.3 * std::sin(yaw), 1e-4);
  EXPECT_NEAR(b.base.getBodyAngularVelocity(b.state)[2], 0.0, 1e-6);
}

TEST(DriveForce, StoresNoEnergy) {
  DriveBase b;
  b.command.hold(0.3, 0.5);
  b.attach();
  b.start(0.0, 0.0, 0.0, 0.1, 0.0, 0.2);
  b.system.realize(b.state, SimTK::Stage::Dynamics);
  EXPECT_EQ(b.system.calcPotentialEnergy(b.state), 0.0);
}

}  // namespace
}  // namespace sar::sim
