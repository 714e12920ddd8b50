#pragma once
/// Shared set-up of the sim::Robot tests: the paper room, default config, free start poses.
/// (C++17-clean: compiled with the Simbody tests.)

#include <cmath>
#include <string>
#include <vector>

#include "engine/config/config.h"
#include "engine/core/pose2.h"
#include "engine/sim/robot.h"
#include "engine/world/world.h"
#include "engine/world/world_loader.h"
#include "tests/support/paper_room.h"

namespace sar::sim::test {

/// The paper room (10 x 10 m, inner wall faces at +-5 m, a 2 x 2 m box in the middle).
using ::sar::test::paper_room;

/// Degrees to radians.
inline double deg(double d) { return d * kPi / 180.0; }

/// Poses with at least a metre of free floor all around, headings spread over the circle.
inline std::vector<Pose2> free_start_poses() {
  return {{-3.0, -3.0, 0.0},    {3.0, 2.0, deg(90)},    {-2.5, 3.0, deg(-135)},
          {2.5, -3.0, deg(30)}, {-3.5, 0.5, deg(180)},  {3.2, -0.4, deg(-60)},
          {0.3, 3.2, deg(200)}, {-0.7, -3.3, deg(-100)}};
}

/// Signed distance from p along unit direction yaw.
inline double along(const Pose2& from, const Pose2& p, double yaw) {
  return (p.x - from.x) * std::cos(yaw) + (p.y - from.y) * std::sin(yaw);
}

/// Signed distance of p to the left of the line through `from` along yaw.
inline double across(const Pose2& from, const Pose2& p, double yaw) {
  return -(p.x - from.x) * std::sin(yaw) + (p.y - from.y) * std::cos(yaw);
}

}  // namespace sar::sim::test
