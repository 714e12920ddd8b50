#include "render/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace sar::render {

OrbitCamera OrbitCamera::overview(const world::World& world) {
  OrbitCamera c;
  const Eigen::Vector2d centre = world.bounds.center();
  c.target = Eigen::Vector3d(centre.x(), centre.y() - 0.04 * world.bounds.sizes().y(), 0.0);
  c.distance = 0.62 * world.bounds.sizes().maxCoeff() / std::tan(0.5 * c.fovy) + 1.0;
  return c;
}

OrbitCamera OrbitCamera::top_down(const world::World& world) {
  OrbitCamera c;
  const Eigen::Vector2d centre = world.bounds.center();
  c.target = Eigen::Vector3d(centre.x(), centre.y(), 0.0);
  c.pitch = 89.5 * kPi / 180.0;
  c.distance = 0.58 * world.bounds.sizes().maxCoeff() / std::tan(0.5 * c.fovy) + 1.0;
  return c;
}

OrbitCamera OrbitCamera::chase(const Pose2& pose) {
  OrbitCamera c;
  c.target = Eigen::Vector3d(pose.x, pose.y, 0.3);
  c.yaw = pose.yaw + kPi;
  c.pitch = 0.45;
  c.distance = 3.2;
  return c;
}

void OrbitCamera::orbit(double dyaw, double dpitch) {
  yaw = wrap_angle(yaw + dyaw);
  pitch = std::clamp(pitch + dpitch, 2.0 * kPi / 180.0, 89.5 * kPi / 180.0);
}

void OrbitCamera::pan(double dx, double dy) {
  // Screen right and screen "up" projected on the floor; one screen height spans the view's
  // height at the target's distance.
  const double span = 2.0 * distance * std::tan(0.5 * fovy);
  const Eigen::Vector3d right(-std::sin(yaw), std::cos(yaw), 0.0);
  const Eigen::Vector3d forward(-std::cos(yaw), -std::sin(yaw), 0.0);
  target += span * (dx * right + dy * forward);
}

void OrbitCamera::zoom(double factor) { distance = std::clamp(distance * factor, 0.5, 80.0); }

Eigen::Vector3d OrbitCamera::eye() const {
  return target + distance * Eigen::Vector3d(std::cos(pitch) * std::cos(yaw),
                                             std::cos(pitch) * std::sin(yaw), std::sin(pitch));
}

ViewCamera OrbitCamera::camera(int width, int height) const {
  ViewCamera c;
  c.view = look_at(eye(), target);
  c.projection = perspective(fovy, static_cast<double>(width) / std::max(1, height),
                             std::max(0.05, 0.02 * distance), 20.0 * distance + 50.0);
  return c;
}

}  // namespace sar::render
