#include "app/common/render_session.h"

#include "render/overview_renderer.h"

namespace sar::app {

RenderSession::RenderSession(const Scene& scene, int kinect_width, int kinect_height,
                             std::uint64_t effects_seed)
    : context_(render::EglContext::create_headless()),
      camera_(sensors::CameraModel::from_config(scene.config.kinect, kinect_width, kinect_height)),
      scene_(scene.world, scene.config.robot, camera_),
      kinect_(scene_, camera_) {
  const sensors::RgbEffects effects = sensors::resolve_rgb_effects(scene.config.kinect_rgb);
  kinect_.set_shaded(effects.shading);
  if (effects.post_process()) effects_.emplace(effects, camera_, effects_seed);
}

const sensors::RgbdFrame& RenderSession::kinect(const Pose2& pose, const sensors::Motion& motion) {
  kinect_.capture(pose, frame_);
  if (effects_) effects_->apply(frame_, motion);
  return frame_;
}

image::Image RenderSession::overview(const std::optional<Pose2>& robot, int width, int height) {
  return render::render_overview(scene_, robot, width, height);
}

}  // namespace sar::app
