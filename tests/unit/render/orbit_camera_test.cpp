// OrbitCamera (CPU only): the eye sits at its distance in the yaw / pitch direction, orbiting
// clamps the pitch, zoom clamps the distance, panning moves in the floor plane, and the view
// it gives looks at its target.
#include "render/orbit_camera.h"

#include <cmath>

#include <gtest/gtest.h>

namespace sar::render {
namespace {

TEST(OrbitCamera, TheEyeIsDistanceAwayAlongYawAndPitch) {
  OrbitCamera c;
  c.target = {1.0, 2.0, 0.0};
  c.yaw = 0.0;  // east of the target
  c.pitch = kPi / 4;
  c.distance = 10.0;
  const Eigen::Vector3d e = c.eye();
  EXPECT_NEAR((e - c.target).norm(), 10.0, 1e-9);
  EXPECT_NEAR(e.x(), 1.0 + 10.0 * std::cos(kPi / 4), 1e-9);
  EXPECT_NEAR(e.y(), 2.0, 1e-9);
  EXPECT_NEAR(e.z(), 10.0 * std::sin(kPi / 4), 1e-9);
}

TEST(OrbitCamera, OrbitWrapsYawAndKeepsPitchBetweenTwoAndEightyNineAndAHalfDegrees) {
  OrbitCamera c;
  c.yaw = 3.0;
  c.orbit(1.0, 10.0);
  EXPECT_NEAR(c.yaw, 4.0 - 2 * kPi, 1e-12);
  EXPECT_NEAR(c.pitch, 89.5 * kPi / 180, 1e-12);
  c.orbit(0.0, -10.0);
  EXPECT_NEAR(c.pitch, 2.0 * kPi / 180, 1e-12);
}

TEST(OrbitCamera, ZoomClampsTheDistanceAndPanStaysOnTheFloor) {
  OrbitCamera c;
  c.zoom(100.0);
  EXPECT_EQ(c.distance, 80.0);
  c.zoom(1e-6);
  EXPECT_EQ(c.distance, 0.5);
  c = OrbitCamera{};  // eye south of the target, looking north
  const Eigen::Vector3d before = c.target;
  c.pan(0.0, 0.5);  // half a screen up: further north
  EXPECT_GT(c.target.y(), before.y());
  EXPECT_NEAR(c.target.x(), before.x(), 1e-9);
  EXPECT_EQ(c.target.z(), 0.0);
  c.pan(0.5, 0.0);  // right: east
  EXPECT_GT(c.target.x(), before.x());
}

TEST(OrbitCamera, TheViewPutsTheTargetStraightAheadAndTheChaseBehindTheRobot) {
  const OrbitCamera c = OrbitCamera::chase({1.0, -1.0, kPi / 2});
  const Eigen::Vector3d e = c.eye();
  EXPECT_LT(e.y(), -1.0) << "behind a robot heading north";
  EXPECT_GT(e.z(), c.target.z());
  const ViewCamera v = c.camera(640, 480);
  const Eigen::Vector4f t = v.view * Eigen::Vector4f(c.target.x(), c.target.y(), c.target.z(), 1);
  EXPECT_NEAR(t.x(), 0.0f, 1e-4);
  EXPECT_NEAR(t.y(), 0.0f, 1e-4);
  EXPECT_NEAR(t.z(), -static_cast<float>(c.distance), 1e-4) << "GL looks down -z";
}

}  // namespace
}  // namespace sar::render
