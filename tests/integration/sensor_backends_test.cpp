// The two sensor backends give the same SensorFrame: the rendered one (OpenGL Kinect,
// depthimage_to_laserscan, apriltag) and the geometric one (ray casting, visibility model).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/laser_scan.h"
#include "engine/sensors/rendered_sensors.h"
#include "engine/world/ray_cast.h"
#include "tests/support/gl_scene.h"
#include "tests/support/poses.h"

namespace sar::test {
namespace {

std::vector<int> ids(const sensors::SensorFrame& f) {
  std::vector<int> out;
  for (const auto& t : f.tags) out.push_back(t.id);
  return out;
}

TEST(SensorBackends, RenderedScanMatchesRayCastGeometry) {
  GlScene& g = gl_scene();
  sensors::RenderedSensors rendered(*g.kinect, g.world, g.camera, g.config, 1);
  const world::RayCaster caster(g.world);
  sensors::SensorFrame f;
  std::vector<double> errors;
  for (const Pose2& pose : free_poses(g.world, 60, g.config.robot.radius + 0.05, 21)) {
    rendered.capture(pose, f);
    const Eigen::Isometry3d cam = g.camera.world_from_optical(pose);
    const Eigen::Vector2d forward = cam.linear().col(2).head<2>().normalized();
    const Eigen::Vector2d left(-forward.y(), forward.x());
    for (std::size_t i = 0; i < f.scan.ranges.size(); i += 5) {
      if (!std::isfinite(f.scan.ranges[i])) continue;
      const double b = f.scan.bearings[i];
      const auto hit = caster.cast(cam.translation().head<2>(),
                                   std::cos(b) * forward + std::sin(b) * left, 10.0);
      ASSERT_TRUE(hit.has_value());
      errors.push_back(std::abs(static_cast<double>(f.scan.ranges[i]) - hit->distance));
    }
  }
  ASSERT_GT(errors.size(), 3000u);
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p99 = errors[errors.size() * 99 / 100];
  std::cout << "rendered scan vs ray cast, " << errors.size() << " beams: median " << 1000 * median
            << " mm, p99 " << 1000 * p99 << " mm\n";
  EXPECT_LE(median, 0.03);
  EXPECT_LE(p99, 0.05);
}

TEST(SensorBackends, AgreeOnScansAndTagsFromManyPoses) {
  GlScene& g = gl_scene();
  sensors::RenderedSensors rendered(*g.kinect, g.world, g.camera, g.config, 1);
  sensors::GeometricSensors geometric(g.world, g.camera, g.config, 1);
  sensors::SensorFrame a, b;
  std::vector<double> diffs;
  int same_tags = 0, poses = 0, validity_mismatch = 0, beams = 0, tagged_poses = 0;
  for (const Pose2& pose : free_poses(g.world, 80, g.config.robot.radius + 0.05, 5)) {
    rendered.capture(pose, a);
    geometric.capture(pose, b);
    ++poses;
    for (std::size_t i = 0; i < a.scan.ranges.size(); ++i) {
      ++beams;
      const float ra = a.scan.ranges[i], rb = b.scan.ranges[i];
      const bool fa = std::isfinite(ra), fb = std::isfinite(rb);
      if (fa && fb)
        diffs.push_back(std::abs(static_cast<double>(ra - rb)));
      else if (fa != fb || (ra < 0.0f) != (rb < 0.0f))
        ++validity_mismatch;  // +inf vs -inf too
    }
    if (ids(a) == ids(b))
      ++same_tags;
    else
      std::cout << "tags differ at (" << pose.x << ", " << pose.y << ", " << pose.yaw
                << "): rendered " << a.tags.size() << ", geometric " << b.tags.size() << "\n";
    if (!a.tags.empty()) ++tagged_poses;
    EXPECT_EQ(a.pairs.size() <= a.tags.size() / 2, true);
  }
  ASSERT_GT(diffs.size(), 10000u);
  std::sort(diffs.begin(), diffs.end());
  const double median = diffs[diffs.size() / 2];
  std::cout << poses << " poses: scan median difference " << 1000 * median << " mm, "
            << validity_mismatch << " of " << beams
            << " beams valid in one backend only; identical tag sets on " << same_tags << " ("
            << tagged_poses << " with tags)\n";
  EXPECT_LE(median, 0.03);
  EXPECT_LE(validity_mismatch, beams / 100);
  EXPECT_GE(same_tags, poses * 95 / 100);
  EXPECT_GE(tagged_poses, 15) << "too few poses see tags for the comparison to mean much";
}

TEST(SensorBackends, BothReportAWallInTheBlindZoneAsTooNearAndItsSectorsAsRangeMin) {
  GlScene& g = gl_scene();
  sensors::RenderedSensors rendered(*g.kinect, g.world, g.camera, g.config, 1);
  sensors::GeometricSensors geometric(g.world, g.camera, g.config, 1);
  // Facing the east wall from 0.31 m (camera 0.4 m away): closer than the Kinect's 0.45 m.
  const Pose2 pose{4.78, 2.5, 0.0};
  sensors::SensorFrame a, b;
  rendered.capture(pose, a);
  geometric.capture(pose, b);
  for (const sensors::SensorFrame* f : {&a, &b}) {
    for (float r : f->scan.ranges) EXPECT_EQ(r, -std::numeric_limits<float>::infinity());
    std::vector<double> sectors;
    sensors::sector_means(f->scan, 11, sectors);
    for (double s : sectors) EXPECT_NEAR(s, g.config.scan.range_min, 1e-9) << "not open space";
  }
}

}  // namespace
}  // namespace sar::test
