// The rendered Kinect depth agrees with exact ray casting of the world's geometry: the GL
// projection, the mount, the read-back orientation and the linear depth are all right.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "engine/world/ray_cast.h"
#include "tests/support/gl_scene.h"
#include "tests/support/poses.h"

namespace sar::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Optical-axis depth of the first wall hit by the horizontal ray through column u, or NaN when
/// nothing is hit within the Kinect's valid range.
double expected_depth(const world::RayCaster& caster, const sensors::CameraModel& cam,
                      const Pose2& base, int u) {
  const Eigen::Isometry3d t = cam.world_from_optical(base);
  const double slope = (u - cam.intrinsics.cx) / cam.intrinsics.fx;  // x / z in the optical frame
  const Eigen::Vector3d dir3 = t.linear() * Eigen::Vector3d(slope, 0.0, 1.0);
  const Eigen::Vector2d dir = dir3.head<2>().normalized();
  const double cos_angle = 1.0 / std::sqrt(1.0 + slope * slope);
  const auto hit = caster.cast(t.translation().head<2>(), dir, cam.depth_max / cos_angle + 1.0);
  if (!hit) return kNaN;
  const double z = hit->distance * cos_angle;
  if (z < cam.depth_min) return -std::numeric_limits<double>::infinity();
  return z <= cam.depth_max ? z : kNaN;
}

TEST(RenderedDepth, MatchesRayCastGeometryFromManyPoses) {
  GlScene& g = gl_scene();
  const world::RayCaster caster(g.world);
  sensors::RgbdFrame f;
  std::vector<double> errors;
  int agree_validity = 0, samples = 0;
  for (const Pose2& pose : free_poses(g.world, 60, g.config.robot.radius + 0.05)) {
    g.kinect->capture(pose, f);
    for (int u = 2; u < f.width; u += 7) {
      const double want = expected_depth(caster, g.camera, pose, u);
      // Rows 239 and 240 straddle the optical axis; a vertical wall has the same z in both.
      for (int v : {239, 240}) {
        const double got = f.depth_at(u, v);
        ++samples;
        if (std::isnan(want) != std::isnan(got)) {
          // Only a hit right at the 5 m limit may fall either side of it.
          if (std::abs((std::isnan(want) ? got : want) - g.camera.depth_max) < 0.03)
            ++agree_validity;
          continue;
        }
        if (std::isinf(want) || std::isinf(got)) {
          // Too near (-inf) on one side only is a hit right at depth_min.
          if (want == got || std::abs((std::isinf(want) ? got : want) - g.camera.depth_min) < 0.03)
            ++agree_validity;
          continue;
        }
        ++agree_validity;
        if (!std::isnan(want)) errors.push_back(std::abs(got - want));
      }
    }
  }
  ASSERT_GT(errors.size(), 2000u);
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  const double p95 = errors[errors.size() * 95 / 100];
  EXPECT_LT(median, 0.001) << "median depth error " << median << " m";
  EXPECT_LT(p95, 0.01) << "95th percentile depth error " << p95 << " m";
  EXPECT_GE(agree_validity, samples * 99 / 100) << agree_validity << " of " << samples;
  std::cout << "depth vs ray cast over " << errors.size() << " beams: median " << 1000 * median
            << " mm, p95 " << 1000 * p95 << " mm\n";
}

TEST(RenderedDepth, NearerThanTheMinimumIsTooNearAndNothingIsMeasuredOutsideTheLimits) {
  GlScene& g = gl_scene();
  sensors::RgbdFrame f;
  // Facing the east wall from 0.31 m: the wall is too near to measure, but it blocks the view.
  g.kinect->capture(Pose2{4.78, 2.5, 0.0}, f);
  int valid = 0;
  for (float d : f.depth) {
    if (std::isnan(d) || d == -std::numeric_limits<float>::infinity()) continue;
    ++valid;
    EXPECT_GE(d, g.camera.depth_min);
    EXPECT_LE(d, g.camera.depth_max);
  }
  EXPECT_EQ(f.depth_at(320, 240), -std::numeric_limits<float>::infinity());
  EXPECT_LT(valid, f.width * f.height / 2);
}

}  // namespace
}  // namespace sar::test
