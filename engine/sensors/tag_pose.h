#pragma once
/// TagPose: apriltag 3.3's estimate_tag_pose (apriltag_pose.c) on fixed-size Eigen matrices.
///
/// The same algorithm, step for step: the homography's pose (homography_to_pose, with its polar
/// decomposition and single-precision square roots), 50 steps of orthogonal iteration (Lu, Hager
/// and Mjolsness 2000), fix_pose_ambiguities' search for a second minimum, 50 more steps from it,
/// and the solution with the smaller object-space error (the first on a tie). The library builds
/// every intermediate with matd_op, which parses its expression and allocates each temporary: it
/// spent about 60 % of the detection stage on these poses. Here nothing is allocated and
/// nothing reaches stderr (Debian's libapriltag prints fix_pose_ambiguities' debug line).
///
/// The results are the library's up to rounding (the order of additions differs): translations
/// within 1e-9 m and rotations within 1e-9 over the poses tests/unit/sensors/tag_pose_test.cpp
/// draws, which compare the two side by side.

#include <Eigen/Core>

namespace sar::sensors {

/// What estimate_tag_pose reads of one detection, in apriltag's pixel coordinates (pixel
/// centres at +0.5).
struct TagPoseInput {
  Eigen::Matrix3d H;     ///< the detection's homography: tag square [-1, 1]^2 to pixels
  double corners[4][2];  ///< the detection's corners p[0..3]
  double tag_size;       ///< black square side, m
  double fx, fy, cx, cy;
};

/// The pose of the tag in the camera frame (x right, y down, z forward).
struct TagPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  double error = 0.0;  ///< object-space error of the chosen solution (the library's return)
};

/// apriltag's estimate_tag_pose(info, pose) for a detection described by in.
TagPose estimate_tag_pose(const TagPoseInput& in);

}  // namespace sar::sensors
