#include "render/view_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sar::render {

Eigen::Matrix4f projection_from_intrinsics(const sensors::Intrinsics& k, double near, double far) {
  // Pixel u (OpenCV, centre of pixel u at u) lands on window x = u + 0.5; image rows run down
  // while GL's y runs up, so v = 0 is the top row after the read-back flip.
  const double w = k.width, h = k.height;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * k.fx / w;
  p(0, 2) = 1.0 - 2.0 * (k.cx + 0.5) / w;
  p(1, 1) = 2.0 * k.fy / h;
  p(1, 2) = 2.0 * (k.cy + 0.5) / h - 1.0;
  p(2, 2) = -(far + near) / (far - near);
  p(2, 3) = -2.0 * far * near / (far - near);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

Eigen::Matrix4f perspective(double fovy, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(0.5 * fovy);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = -(far + near) / (far - near);
  p(2, 3) = -2.0 * far * near / (far - near);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

Eigen::Matrix4f look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m.cast<float>();
}

ViewCamera kinect_camera(const sensors::CameraModel& camera, const Pose2& base) {
  // GL eye coordinates are the optical frame with y and z flipped (GL looks down -z, y up).
  Eigen::Matrix4d gl_from_optical = Eigen::Matrix4d::Identity();
  gl_from_optical(1, 1) = -1.0;
  gl_from_optical(2, 2) = -1.0;
  ViewCamera c;
  c.view = (gl_from_optical * camera.world_from_optical(base).inverse().matrix()).cast<float>();
  c.projection = projection_from_intrinsics(camera.intrinsics, 0.05, 50.0);
  return c;
}

ViewCamera overview_camera(const world::World& world, int width, int height) {
  const Eigen::Vector2d centre = world.bounds.center();
  const Eigen::Vector2d extent = world.bounds.sizes();
  const double aspect = static_cast<double>(width) / height;
  const double fovy = 45.0 * std::numbers::pi / 180.0;
  // Far enough back that the whole floor fits both ways, looking down at 56 degrees.
  const double span = std::max(extent.y(), extent.x() / aspect);
  const double distance = 0.56 * span / std::tan(0.5 * fovy) + 1.0;
  const double elevation = 56.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d target(centre.x(), centre.y() - 0.04 * extent.y(), 0.0);
  const Eigen::Vector3d eye =
      target + distance * Eigen::Vector3d(0.0, -std::cos(elevation), std::sin(elevation));
  ViewCamera c;
  c.view = look_at(eye, target);
  c.projection = perspective(fovy, aspect, 0.1, 4.0 * distance);
  return c;
}

}  // namespace sar::render
