#pragma once
/// Shared set-up of the mapping tests: the paper room, hand-made scans, exact ray-cast Kinect
/// scans.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/core/pose2.h"
#include "engine/mapping/costmap.h"
#include "engine/sensors/camera_model.h"
#include "engine/sensors/laser_scan.h"
#include "engine/world/ray_cast.h"
#include "engine/world/world.h"
#include "engine/world/world_loader.h"
#include "tests/support/paper_room.h"

namespace sar::mapping::test {

inline constexpr float kNoReturn = std::numeric_limits<float>::infinity();

/// The paper room (10 x 10 m, inner wall faces at +-5 m, a 2 x 2 m box in the middle).
using ::sar::test::paper_room;

/// A scan of the given beams (bearing, range) with range limits [0, range_max].
inline sensors::LaserScan beams(const std::vector<std::pair<double, float>>& bearing_range,
                                double range_max) {
  sensors::LaserScan s;
  s.range_max = range_max;
  for (const auto& [bearing, range] : bearing_range) {
    s.bearings.push_back(bearing);
    s.ranges.push_back(range);
  }
  if (!s.bearings.empty()) {
    s.angle_min = s.bearings.front();
    s.angle_max = s.bearings.back();
  }
  return s;
}

/// Where a Kinect scan of a base at pose starts and which way it faces.
struct ScanOrigin {
  Eigen::Vector2d origin;
  double heading = 0.0;
};

/// The optical centre and floor heading of the default Kinect on a base at pose.
inline ScanOrigin kinect_origin(const Pose2& pose) {
  const Eigen::Isometry3d t = sensors::CameraModel{}.world_from_optical(pose);
  const Eigen::Vector3d z = t.linear().col(2);
  return {t.translation().head<2>(), std::atan2(z.y(), z.x())};
}

/// A perfect 640-beam Kinect scan: exact ray casts, +inf outside [range_min, range_max].
inline void kinect_scan(const world::RayCaster& caster, const ScanOrigin& at,
                        sensors::LaserScan& scan, double range_min = 0.45, double range_max = 5.0) {
  const sensors::Intrinsics k;
  scan.range_min = range_min;
  scan.range_max = range_max;
  scan.bearings.resize(static_cast<std::size_t>(k.width));
  scan.ranges.resize(static_cast<std::size_t>(k.width));
  for (int i = 0; i < k.width; ++i) {
    const int u = k.width - 1 - i;  // beam 0 is the rightmost column
    const double bearing = -std::atan((u - k.cx) / k.fx);
    const double a = at.heading + bearing;
    const auto hit = caster.cast(at.origin, Eigen::Vector2d(std::cos(a), std::sin(a)), range_max);
    const auto index = static_cast<std::size_t>(i);
    scan.bearings[index] = bearing;
    scan.ranges[index] =
        hit && hit->distance >= range_min ? static_cast<float>(hit->distance) : kNoReturn;
  }
  scan.angle_min = scan.bearings.front();
  scan.angle_max = scan.bearings.back();
  scan.angle_increment = (scan.angle_max - scan.angle_min) / (k.width - 1);
}

/// Sets every cell of map whose centre lies in box to value.
inline void fill(Costmap& map, const Eigen::AlignedBox2d& box, std::uint8_t value) {
  const auto [x0, x1] = map.geometry().columns_between(box.min().x(), box.max().x());
  const auto [y0, y1] = map.geometry().rows_between(box.min().y(), box.max().y());
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) map.set(x, y, value);
}

/// An axis-aligned box from its corners.
inline Eigen::AlignedBox2d box(double x0, double y0, double x1, double y1) {
  return {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)};
}

}  // namespace sar::mapping::test
