#include "render/kinect_renderer.h"

#include <limits>

namespace sar::render {

KinectRenderer::KinectRenderer(const SceneRenderer& scene, const sensors::CameraModel& camera)
    : scene_(scene), camera_(camera), target_(camera.intrinsics.width, camera.intrinsics.height) {}

void KinectRenderer::capture(const Pose2& base, sensors::RgbdFrame& frame) {
  target_.begin(kBackground[0], kBackground[1], kBackground[2]);
  // The robot does not see itself: its own body is left out of the Kinect's view.
  scene_.draw(kinect_camera(camera_, base), std::nullopt);
  frame.width = target_.width();
  frame.height = target_.height();
  target_.read_rgb(frame.rgb);
  target_.read_depth(frame.depth);
  const float lo = static_cast<float>(camera_.depth_min), hi = static_cast<float>(camera_.depth_max);
  // The background reads 0 (no surface): invalid. A surface nearer than depth_min is -inf (too
  // near to measure, but it blocks the view), one beyond depth_max is invalid (NaN).
  for (float& d : frame.depth) {
    if (d > 0.0f && d < lo) d = -std::numeric_limits<float>::infinity();
    else if (!(d >= lo && d <= hi)) d = std::numeric_limits<float>::quiet_NaN();
  }
}

}  // namespace sar::render
