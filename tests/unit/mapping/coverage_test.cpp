// End to end: perfect ray-cast Kinect scans along a loop around the paper room map it completely.
#include <cmath>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "engine/config/config.h"
#include "engine/mapping/costmap.h"
#include "engine/mapping/ground_truth.h"
#include "tests/unit/mapping/scan_fixture.h"

namespace sar::mapping {
namespace {

/// Waypoints every metre along the square x, y in [-3, 3], 2 m from the box and from the walls.
std::vector<Eigen::Vector2d> loop_around_the_box() {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 6; ++k) points.emplace_back(-3.0 + k, -3.0);
  for (int k = 0; k < 6; ++k) points.emplace_back(3.0, -3.0 + k);
  for (int k = 0; k < 6; ++k) points.emplace_back(3.0 - k, 3.0);
  for (int k = 0; k < 6; ++k) points.emplace_back(-3.0, 3.0 - k);
  return points;
}

TEST(Coverage, PerfectScansAroundThePaperRoomReachCompleteCoverage) {
  const world::World& room = test::paper_room();
  const world::RayCaster caster(room);
  const Config config;
  Costmap map(room, config.mapping);
  const GroundTruth truth(room, map);
  sensors::LaserScan scan;
  double previous = 0.0;
  double first = -1.0;
  for (const Eigen::Vector2d& p : loop_around_the_box()) {
    // Eight 57-degree views 45 degrees apart: a full turn on the spot at every waypoint.
    for (int k = 0; k < 8; ++k) {
      const Pose2 pose{p.x(), p.y(), k * sar::kPi / 4};
      const test::ScanOrigin at = test::kinect_origin(pose);
      test::kinect_scan(caster, at, scan, config.scan.range_min, config.scan.range_max);
      map.update(at.origin, at.heading, scan);
      map.clear_footprint(pose.position(), config.robot.radius);
    }
    const double c = truth.coverage(map);
    EXPECT_GE(c, previous);  // knowledge only grows
    if (first < 0.0) first = c;
    previous = c;
  }
  std::cout << "[ coverage ] after the first waypoint: " << first << ", the loop: " << previous
            << "\n";
  EXPECT_LT(first, 0.5);  // one turn on the spot sees well under half the room
  EXPECT_GE(previous, config.episode.coverage_complete);
  EXPECT_LE(previous, 1.0);
}

}  // namespace
}  // namespace sar::mapping
