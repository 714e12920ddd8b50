#include "engine/sensors/camera_model.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace sar::sensors {
namespace {

TEST(CameraModel, PaperKinectHasTheDatasheetIntrinsics) {
  const CameraModel m = CameraModel::from_config(KinectConfig{});
  EXPECT_EQ(m.intrinsics.width, 640);
  EXPECT_EQ(m.intrinsics.height, 480);
  EXPECT_NEAR(m.intrinsics.fx, 589.37, 0.01);  // 320 / tan(28.5 deg)
  EXPECT_DOUBLE_EQ(m.intrinsics.fy, m.intrinsics.fx);
  EXPECT_DOUBLE_EQ(m.intrinsics.cx, 319.5);
  EXPECT_DOUBLE_EQ(m.intrinsics.cy, 239.5);
  EXPECT_NEAR(m.horizontal_fov(), 57.0 * std::numbers::pi / 180.0, 1e-12);
  const double vfov = 2.0 * std::atan(240.0 / m.intrinsics.fy);
  EXPECT_NEAR(vfov * 180.0 / std::numbers::pi, 44.0, 0.5);
}

TEST(CameraModel, ResizingKeepsTheFieldOfView) {
  const CameraModel m = CameraModel::from_config(KinectConfig{}, 320, 240);
  EXPECT_NEAR(m.horizontal_fov(), 57.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.intrinsics.cx, 159.5);
}

TEST(CameraModel, OpticalCentreSitsOnTheMountBehindTheBaseCentre) {
  const CameraModel m = CameraModel::from_config(KinectConfig{});
  const Eigen::Isometry3d t = m.world_from_optical(Pose2{1.0, 2.0, std::numbers::pi / 2});
  // Facing +y, so "behind" is -y.
  EXPECT_NEAR(t.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(t.translation().y(), 2.0 - 0.087, 1e-12);
  EXPECT_NEAR(t.translation().z(), 0.297, 1e-12);
  // Optical z (forward) is the heading, x is to the right (-x world when facing +y), y is down.
  EXPECT_TRUE(t.linear().col(2).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(t.linear().col(0).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE(t.linear().col(1).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
}

TEST(CameraModel, ProjectsAheadToTheCentreAndLeftToSmallerColumns) {
  const CameraModel m = CameraModel::from_config(KinectConfig{});
  const Pose2 base{0, 0, 0};
  const auto ahead = m.project(base, {3.0 - 0.087, 0.0, 0.297});
  ASSERT_TRUE(ahead.has_value());
  EXPECT_NEAR(ahead->x(), 319.5, 1e-9);
  EXPECT_NEAR(ahead->y(), 239.5, 1e-9);
  const auto left_high = m.project(base, {2.0, 0.5, 0.6});
  ASSERT_TRUE(left_high.has_value());
  EXPECT_LT(left_high->x(), 319.5);  // left of the robot is left in the image
  EXPECT_LT(left_high->y(), 239.5);  // above the camera is up in the image
  EXPECT_FALSE(m.project(base, {-1.0, 0.0, 0.3}).has_value());
}

}  // namespace
}  // namespace sar::sensors
