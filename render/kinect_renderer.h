#pragma once
/// KinectRenderer: the rendered RgbdSource, a simulated Kinect v1 drawn with OpenGL.

#include <vector>

#include "engine/sensors/camera_model.h"
#include "engine/sensors/rgbd_source.h"
#include "render/framebuffer.h"
#include "render/scene_renderer.h"

namespace sar::render {

/// Renders the Kinect's RGB and depth for a robot pose. Needs the GL context current on the
/// calling thread for its whole life; allocates nothing per frame once the frame is sized.
class KinectRenderer : public sensors::RgbdSource {
 public:
  /// Uses `scene` (not owned; must outlive this) and renders at the camera's resolution.
  KinectRenderer(const SceneRenderer& scene, const sensors::CameraModel& camera);

  /// RGB (sRGB, top row first) and depth in metres, -inf nearer than depth_min, NaN
  /// beyond depth_max or where nothing was drawn.
  void capture(const Pose2& base, sensors::RgbdFrame& frame) override;

  /// The camera it renders for.
  const sensors::CameraModel& camera() const { return camera_; }

 private:
  const SceneRenderer& scene_;
  sensors::CameraModel camera_;
  Framebuffer target_;
};

}  // namespace sar::render
