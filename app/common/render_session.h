#pragma once
/// RenderSession: a headless EGL context with the scene uploaded, for the CLI and the GUI.

#include <cstdint>
#include <memory>
#include <optional>

#include "app/common/scene.h"
#include "engine/sensors/camera_effects.h"
#include "engine/sensors/camera_model.h"
#include "engine/sensors/rgbd_source.h"
#include "image/image.h"
#include "render/egl_context.h"
#include "render/kinect_renderer.h"
#include "render/scene_renderer.h"

namespace sar::app {

/// Owns the GL context (created first, destroyed last) and the renderers that use it.
class RenderSession {
 public:
  /// kinect_width/height > 0 re-size the Kinect keeping its field of view. The Kinect is shaded
  /// as the config's kinect.rgb says; effects_seed seeds kinect()'s camera effects.
  RenderSession(const Scene& scene, int kinect_width = 0, int kinect_height = 0,
                std::uint64_t effects_seed = 1);

  /// The Kinect frame of a robot at pose moving with `motion`, with the config's camera effects
  /// (kinect.rgb) applied; the rendered sensors apply their own to kinect_source()'s frames.
  const sensors::RgbdFrame& kinect(const Pose2& pose, const sensors::Motion& motion = {});
  /// A third-person view of the world, with the robot drawn at `robot` when given.
  image::Image overview(const std::optional<Pose2>& robot, int width, int height);
  /// The Kinect renderer, as the rendered sensor backend's frame source.
  render::KinectRenderer& kinect_source() { return kinect_; }
  /// The Kinect model in use.
  const sensors::CameraModel& camera() const { return camera_; }

 private:
  std::unique_ptr<render::EglContext> context_;
  sensors::CameraModel camera_;
  render::SceneRenderer scene_;
  render::KinectRenderer kinect_;
  std::optional<sensors::CameraEffects> effects_;
  sensors::RgbdFrame frame_;
};

}  // namespace sar::app
