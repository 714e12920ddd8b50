#pragma once
/// ViewCamera: view and projection matrices for the Kinect and the third-person views.

#include <Eigen/Core>

#include "engine/core/pose2.h"
#include "engine/sensors/camera_model.h"
#include "engine/world/world.h"

namespace sar::render {

/// OpenGL view (world to eye) and projection matrices.
struct ViewCamera {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
};

/// Projection that reproduces pinhole intrinsics exactly (pixel centres, cx/cy off-centre).
Eigen::Matrix4f projection_from_intrinsics(const sensors::Intrinsics& k, double near, double far);
/// Perspective projection from a vertical field of view.
Eigen::Matrix4f perspective(double fovy, double aspect, double near, double far);
/// Right-handed look-at view matrix, z up.
Eigen::Matrix4f look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

/// What the robot's Kinect sees from a base pose.
ViewCamera kinect_camera(const sensors::CameraModel& camera, const Pose2& base);
/// A third-person view of the whole world from above its southern side.
ViewCamera overview_camera(const world::World& world, int width, int height);

}  // namespace sar::render
