#pragma once
/// Pose2: a planar pose (x, y on the floor, yaw about z), REP-103 world frame, metres and radians.
/// (Kept C++17-clean: the Simbody translation units that include it compile as C++17.)

#include <cmath>

#include <Eigen/Core>

namespace sar {

/// pi, for headers that C++17 code includes too (std::numbers is C++20).
inline constexpr double kPi = 3.14159265358979323846;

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
  a = std::remainder(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace sar
