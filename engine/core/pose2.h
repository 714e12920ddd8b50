#pragma once
/// Pose2: a planar pose (x, y on the floor, yaw about z), REP-103 world frame, metres and radians.

#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace sar {

/// Planar pose of a body in the world frame.
struct Pose2 {
  double x = 0.0;    ///< metres
  double y = 0.0;    ///< metres
  double yaw = 0.0;  ///< radians, counter-clockwise from +x

  /// Position as a vector.
  Eigen::Vector2d position() const { return {x, y}; }
  /// Unit heading vector.
  Eigen::Vector2d heading() const { return {std::cos(yaw), std::sin(yaw)}; }
  /// Maps a point from this pose's frame to the world frame.
  Eigen::Vector2d to_world(const Eigen::Vector2d& local) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * local.x() - s * local.y(), y + s * local.x() + c * local.y()};
  }
};

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

}  // namespace sar
