#include "app/common/render_session.h"

#include "render/overview_renderer.h"

namespace sar::app {

RenderSession::RenderSession(const Scene& scene, int kinect_width, int kinect_height)
    : context_(render::EglContext::create_headless()),
      camera_(sensors::CameraModel::from_config(scene.config.kinect, kinect_width, kinect_height)),
      scene_(scene.world, scene.config.robot, camera_),
      kinect_(scene_, camera_) {}

const sensors::RgbdFrame& RenderSession::kinect(const Pose2& pose) {
  kinect_.capture(pose, frame_);
  return frame_;
}

image::Image RenderSession::overview(const std::optional<Pose2>& robot, int width, int height) {
  return render::render_overview(scene_, robot, width, height);
}

}  // namespace sar::app
