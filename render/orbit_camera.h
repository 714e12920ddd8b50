#pragma once
/// OrbitCamera: the GUI's interactive third-person camera (orbit, pan, zoom; top-down and chase
/// presets).

#include <Eigen/Core>

#include "engine/core/pose2.h"
#include "engine/world/world.h"
#include "render/view_camera.h"

namespace sar::render {

/// A camera circling a target point on the floor, z up. Angles in radians: yaw is the compass
/// direction from the target to the eye (0 = eye east of the target), pitch the elevation.
struct OrbitCamera {
  Eigen::Vector3d target{0.0, 0.0, 0.0};
  double yaw = -kPi / 2;   ///< eye south of the target, looking north
  double pitch = 0.95;     ///< ~54 degrees above the floor
  double distance = 15.0;  ///< m from the target
  double fovy = 45.0 * kPi / 180.0;

  /// The whole world from above its southern side (as overview_camera frames it).
  static OrbitCamera overview(const world::World& world);
  /// Straight down on the world, north up.
  static OrbitCamera top_down(const world::World& world);
  /// Behind and above a robot at pose, looking the way it heads.
  static OrbitCamera chase(const Pose2& pose);

  /// Turns about the target: dx, dy in radians of yaw and pitch (pitch stays in (2°, 89.5°)).
  void orbit(double dyaw, double dpitch);
  /// Moves the target in the floor plane by screen fractions (dx right, dy up) of the view.
  void pan(double dx, double dy);
  /// Multiplies the distance by factor (clamped to 0.5–80 m).
  void zoom(double factor);

  /// Eye position in the world.
  Eigen::Vector3d eye() const;
  /// View and projection for a width x height viewport.
  ViewCamera camera(int width, int height) const;
};

}  // namespace sar::render
