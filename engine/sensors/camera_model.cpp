#include "engine/sensors/camera_model.h"

#include <cmath>
#include <numbers>

namespace sar::sensors {

CameraModel CameraModel::from_config(const KinectConfig& k, int width, int height) {
  CameraModel m;
  Intrinsics& in = m.intrinsics;
  in.width = width > 0 ? width : k.width;
  in.height = height > 0 ? height : k.height;
  const double half_fov = 0.5 * k.horizontal_fov_deg * std::numbers::pi / 180.0;
  in.fx = 0.5 * in.width / std::tan(half_fov);
  in.fy = in.fx;  // square pixels: the vertical field of view follows from the aspect ratio
  in.cx = 0.5 * (in.width - 1);
  in.cy = 0.5 * (in.height - 1);
  m.mount = {k.mount_x, k.mount_y, k.mount_z};
  m.depth_min = k.depth_min;
  m.depth_max = k.depth_max;
  return m;
}

Eigen::Isometry3d CameraModel::world_from_optical(const Pose2& base) const {
  // Columns: optical x (right) = -base y, optical y (down) = -z, optical z (forward) = base x.
  Eigen::Matrix3d base_from_optical;
  base_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Matrix3d world_from_base =
      Eigen::AngleAxisd(base.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = world_from_base * base_from_optical;
  t.translation() = Eigen::Vector3d(base.x, base.y, 0.0) + world_from_base * mount;
  return t;
}

std::optional<Eigen::Vector2d> CameraModel::project(const Pose2& base,
                                                    const Eigen::Vector3d& world) const {
  const Eigen::Vector3d p = world_from_optical(base).inverse() * world;
  if (p.z() <= 1e-9) return std::nullopt;
  return Eigen::Vector2d(intrinsics.fx * p.x() / p.z() + intrinsics.cx,
                         intrinsics.fy * p.y() / p.z() + intrinsics.cy);
}

double CameraModel::horizontal_fov() const {
  return 2.0 * std::atan(0.5 * intrinsics.width / intrinsics.fx);
}

}  // namespace sar::sensors
