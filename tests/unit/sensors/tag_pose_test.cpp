// estimate_tag_pose (engine/sensors/tag_pose.h) against libapriltag's own, side by side, on
// detections drawn over the Kinect's view: near and far, oblique and frontal (where the two
// local minima of the pose error are close), with corner noise.
#include "engine/sensors/tag_pose.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/common/matd.h>
}

#include "engine/config/config.h"
#include "engine/sensors/camera_model.h"

namespace sar::sensors {
namespace {

/// A 3 x 3 matd_t made by hand: libapriltag 3.3 exports neither matd_create nor matd_destroy
/// (a matd_t is one calloc'd block, header and data).
matd_t* new_matrix(const Eigen::Matrix3d& m) {
  auto* out = static_cast<matd_t*>(std::calloc(1, sizeof(matd_t) + 9 * sizeof(double)));
  out->nrows = 3;
  out->ncols = 3;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) MATD_EL(out, r, c) = m(r, c);
  return out;
}

/// The library's estimate, with its debug line on stderr sent to /dev/null.
TagPose library_pose(const TagPoseInput& in) {
  apriltag_detection_t det{};
  det.H = new_matrix(in.H);
  for (int i = 0; i < 4; ++i) {
    det.p[i][0] = in.corners[i][0];
    det.p[i][1] = in.corners[i][1];
  }
  apriltag_detection_info_t info{&det, in.tag_size, in.fx, in.fy, in.cx, in.cy};
  apriltag_pose_t pose{nullptr, nullptr};
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  const int null_fd = ::open("/dev/null", O_WRONLY);
  ::dup2(null_fd, STDERR_FILENO);
  TagPose out;
  out.error = estimate_tag_pose(&info, &pose);
  std::fflush(stderr);
  ::dup2(saved, STDERR_FILENO);
  ::close(saved);
  ::close(null_fd);
  for (int r = 0; r < 3; ++r) {
    out.t(r) = MATD_EL(pose.t, r, 0);
    for (int c = 0; c < 3; ++c) out.R(r, c) = MATD_EL(pose.R, r, c);
  }
  std::free(pose.R);
  std::free(pose.t);
  std::free(det.H);
  return out;
}

/// A detection of a tag of side `size` at rotation R and translation t (camera frame), its
/// corners moved by up to `noise` px: apriltag's H maps the tag square's (x, y) in [-1, 1]^2 to
/// pixels, H = K [s r1, s r2, t] up to a scale (any sign), and p[i] is H at (-1, 1), (1, 1),
/// (1, -1), (-1, -1).
TagPoseInput detection(const Eigen::Matrix3d& R, const Eigen::Vector3d& t, double size,
                       double scale, double noise, std::mt19937& rng) {
  const Intrinsics k = CameraModel::from_config(KinectConfig{}).intrinsics;
  Eigen::Matrix3d K;
  K << k.fx, 0, k.cx + 0.5, 0, k.fy, k.cy + 0.5, 0, 0, 1;
  const double s = size / 2;
  Eigen::Matrix3d A;
  A.col(0) = s * R.col(0);
  A.col(1) = s * R.col(1);
  A.col(2) = t;
  TagPoseInput in;
  in.H = scale * K * A;
  std::uniform_real_distribution<double> jitter(-noise, noise);
  const double corner[4][2] = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = in.H * Eigen::Vector3d(corner[i][0], corner[i][1], 1);
    in.corners[i][0] = p.x() / p.z() + jitter(rng);
    in.corners[i][1] = p.y() / p.z() + jitter(rng);
  }
  in.tag_size = size;
  in.fx = k.fx;
  in.fy = k.fy;
  in.cx = k.cx + 0.5;
  in.cy = k.cy + 0.5;
  return in;
}

TEST(TagPose, EqualsTheLibrarysEstimateOverTheKinectsView) {
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double deg = M_PI / 180.0;
  int second_chosen = 0, frontal = 0;
  double worst_t = 0, worst_R = 0;
  for (int n = 0; n < 3000; ++n) {
    // Every third tag nearly frontal (within 3 degrees), where the ambiguity is hardest.
    const double spread = n % 3 == 0 ? 3 * deg : 75 * deg;
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd((2 * unit(rng) - 1) * spread, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd((2 * unit(rng) - 1) * std::min(spread, 40 * deg),
                           Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd((2 * unit(rng) - 1) * M_PI, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    const double z = 0.4 + 5.6 * unit(rng);
    const Eigen::Vector3d t((2 * unit(rng) - 1) * 0.4 * z, (2 * unit(rng) - 1) * 0.3 * z, z);
    const double size = n % 2 == 0 ? 0.16 : 0.32;
    const double scale = (unit(rng) < 0.5 ? -1 : 1) * (0.01 + unit(rng));
    const double noise = n % 4 == 0 ? 0.0 : 0.5 * unit(rng);
    const TagPoseInput in = detection(R, t, size, scale, noise, rng);
    const TagPose mine = estimate_tag_pose(in);
    const TagPose lib = library_pose(in);
    const double dt = (mine.t - lib.t).norm(), dR = (mine.R - lib.R).cwiseAbs().maxCoeff();
    ASSERT_LT(dt, 1e-9) << "pose " << n << ": t " << mine.t.transpose() << " against the library's "
                        << lib.t.transpose();
    ASSERT_LT(dR, 1e-9) << "pose " << n;
    ASSERT_NEAR(mine.error, lib.error, 1e-9 * std::max(1.0, lib.error)) << "pose " << n;
    if (noise == 0.0) {  // a perfect detection gives back the true pose, up to the ambiguity
      EXPECT_LT((mine.t - t).norm(), 1e-3 * z) << "pose " << n;
    }
    worst_t = std::max(worst_t, dt);
    worst_R = std::max(worst_R, dR);
    if ((mine.R - R).norm() > 0.1) ++second_chosen;
    if (n % 3 == 0) ++frontal;
  }
  std::printf(
      "tag pose: worst difference from the library %.2g m, %.2g in R; %d of 3000 poses "
      "away from the drawn rotation (%d nearly frontal)\n",
      worst_t, worst_R, second_chosen, frontal);
}

TEST(TagPose, PicksTheSecondMinimumWhereTheLibraryDoes) {
  // A small tag far away and seen obliquely, with noisy corners: the first (homography) estimate
  // lands in the wrong minimum often enough for the choice between the two to be exercised.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int differs_from_first = 0;
  for (int n = 0; n < 2000; ++n) {
    const double yaw = (2 * unit(rng) - 1) * 60 * M_PI / 180;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d t(0.2 * (2 * unit(rng) - 1), 0.1, 3.0 + 2.0 * unit(rng));
    const TagPoseInput in = detection(R, t, 0.16, 1.0, 1.0, rng);
    const TagPose mine = estimate_tag_pose(in), lib = library_pose(in);
    ASSERT_LT((mine.t - lib.t).norm(), 1e-9) << "pose " << n;
    ASSERT_LT((mine.R - lib.R).cwiseAbs().maxCoeff(), 1e-9) << "pose " << n;
    if ((mine.R - R).norm() > 0.2) ++differs_from_first;
  }
  // Not a tautology of the comparison above: the set must reach the ambiguous cases.
  EXPECT_GT(differs_from_first, 0);
  std::printf("tag pose: %d of 2000 oblique far poses in the other minimum\n", differs_from_first);
}

}  // namespace
}  // namespace sar::sensors
