#pragma once
/// CameraModel: pinhole intrinsics of the Kinect and its mount on the base (optical frame z fwd).

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/config/config.h"
#include "engine/core/pose2.h"

namespace sar::sensors {

/// Pinhole camera intrinsics, OpenCV convention (pixel (0,0) is the centre of the top-left pixel).
struct Intrinsics {
  int width = 640;
  int height = 480;
  double fx = 589.37;
  double fy = 589.37;
  double cx = 319.5;
  double cy = 239.5;
};

/// The Kinect on the robot: intrinsics plus where the optical centre sits on the base.
struct CameraModel {
  Intrinsics intrinsics;
  Eigen::Vector3d mount{-0.087, 0.0,
                        0.297};  ///< optical centre in the base frame (x fwd, y left, z up)
  double depth_min = 0.45;       ///< m
  double depth_max = 5.0;        ///< m

  /// The Kinect of the config; width/height > 0 re-size the image keeping the field of view.
  static CameraModel from_config(const KinectConfig& k, int width = 0, int height = 0);

  /// Optical frame (z forward, x right, y down) to world, for a base at pose on the floor.
  Eigen::Isometry3d world_from_optical(const Pose2& base) const;
  /// Projects a world point to pixel coordinates; nullopt when behind the camera.
  std::optional<Eigen::Vector2d> project(const Pose2& base, const Eigen::Vector3d& world) const;
  /// Horizontal field of view, radians.
  double horizontal_fov() const;
};

}  // namespace sar::sensors
