#include "engine/sensors/laser_scan.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace sar::sensors {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

RgbdFrame flat_frame(const CameraModel& cam, float z) {
  RgbdFrame f;
  f.width = cam.intrinsics.width;
  f.height = cam.intrinsics.height;
  f.depth.assign(static_cast<std::size_t>(f.width) * f.height, z);
  return f;
}

struct ScanFixture : ::testing::Test {
  CameraModel cam = CameraModel::from_config(KinectConfig{});
  ScanConfig config;
  ScanGeometry geometry{cam, config};
  LaserScan scan;
};

TEST_F(ScanFixture, MetadataFollowsDepthimageToLaserscan) {
  geometry.init(scan);
  ASSERT_EQ(scan.ranges.size(), 640u);
  // Beam 0 is the image's rightmost column: negative bearing (right), as ROS's angle_min.
  EXPECT_NEAR(scan.angle_min, -std::atan((639 - 319.5) / cam.intrinsics.fx), 1e-12);
  EXPECT_NEAR(scan.angle_max, std::atan(319.5 / cam.intrinsics.fx), 1e-12);
  EXPECT_NEAR(scan.angle_increment, (scan.angle_max - scan.angle_min) / 639, 1e-15);
  EXPECT_EQ(geometry.column(0), 639);
  // (int)(cy - scan_height / 2) = (int)(234.5): rows 234..243.
  EXPECT_EQ(geometry.first_row(), 234);
  EXPECT_EQ(geometry.rows(), 10);
  for (std::size_t i = 1; i < scan.bearings.size(); ++i)
    EXPECT_GT(scan.bearings[i], scan.bearings[i - 1]);
}

TEST_F(ScanFixture, AFlatWallGivesTheRangeInTheHorizontalPlane) {
  geometry.from_depth(flat_frame(cam, 2.0f), scan);
  for (int i = 0; i < geometry.beams(); i += 37) {
    const double slope = (geometry.column(i) - cam.intrinsics.cx) / cam.intrinsics.fx;
    EXPECT_NEAR(scan.ranges[static_cast<std::size_t>(i)], 2.0 * std::sqrt(1 + slope * slope), 1e-5);
  }
}

TEST_F(ScanFixture, TakesTheNearestValidReturnOfTheBandAndIgnoresRowsOutsideIt) {
  RgbdFrame f = flat_frame(cam, kNaN);
  const int u = 319;  // beam 320
  f.depth[static_cast<std::size_t>(240) * 640 + u] = 3.0f;
  f.depth[static_cast<std::size_t>(236) * 640 + u] = 2.5f;
  f.depth[static_cast<std::size_t>(100) * 640 + u] = 1.0f;  // outside the band: ignored
  f.depth[static_cast<std::size_t>(238) * 640 + u] = 0.2f;  // below range_min: ignored
  geometry.from_depth(f, scan);
  EXPECT_NEAR(scan.ranges[320], 2.5, 1e-4);
  EXPECT_TRUE(std::isinf(scan.ranges[0]) && scan.ranges[0] > 0);  // no valid value: +inf
}

TEST_F(ScanFixture, AColumnSeeingOnlyTheBlindZoneIsTooNear) {
  RgbdFrame f = flat_frame(cam, kNaN);
  const int u = geometry.column(320), w = geometry.column(100);
  f.depth[static_cast<std::size_t>(238) * 640 + u] = -std::numeric_limits<float>::infinity();
  f.depth[static_cast<std::size_t>(238) * 640 + w] = 0.3f;  // measured, but below range_min
  geometry.from_depth(f, scan);
  EXPECT_EQ(scan.ranges[320], -std::numeric_limits<float>::infinity());
  EXPECT_EQ(scan.ranges[100], -std::numeric_limits<float>::infinity());
  EXPECT_EQ(scan.ranges[0], std::numeric_limits<float>::infinity());  // nothing at all: no return
}

TEST_F(ScanFixture, ReturnsBeyondRangeMaxAreNoReturn) {
  geometry.from_depth(flat_frame(cam, 4.9f), scan);
  // At the image edge r = 4.9 / cos(28.5 deg) > 5 m: dropped; in the middle 4.9 m: kept.
  EXPECT_TRUE(std::isinf(scan.ranges[0]));
  EXPECT_NEAR(scan.ranges[320], 4.9, 1e-3);
}

TEST_F(ScanFixture, SectorsAverageFiniteRangesRightToLeftAndDefaultToRangeMax) {
  geometry.init(scan);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i)
    scan.ranges[i] = scan.bearings[i] < 0 ? 1.0f : std::numeric_limits<float>::infinity();
  std::vector<double> s;
  sector_means(scan, 11, s);
  ASSERT_EQ(s.size(), 11u);
  EXPECT_DOUBLE_EQ(s[0], 1.0);   // rightmost sector
  EXPECT_DOUBLE_EQ(s[10], 5.0);  // leftmost: no returns -> range_max
}

TEST_F(ScanFixture, TooNearBeamsCountAsRangeMinInTheirSector) {
  geometry.init(scan);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i)
    scan.ranges[i] = scan.bearings[i] < 0 ? -std::numeric_limits<float>::infinity() : 1.0f;
  scan.ranges.back() = std::numeric_limits<float>::infinity();  // a no-return beam: not counted
  std::vector<double> s;
  sector_means(scan, 11, s);
  EXPECT_NEAR(s[0], config.range_min, 1e-9);  // a wall in the blind zone is near, not open space
  EXPECT_DOUBLE_EQ(s[10], 1.0);
}

}  // namespace
}  // namespace sar::sensors
