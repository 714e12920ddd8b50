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

  /// RGB (sRGB, top row first), its grey image, and depth in metres, -inf nearer than
  /// depth_min, NaN beyond depth_max or where nothing was drawn.
  void capture(const Pose2& base, sensors::RgbdFrame& frame) override;
  /// What the rendered sensors read: the grey image and only depth rows [first_row, first_row +
  /// rows). rgb and the other depth rows wait for complete().
  void capture_depth_rows(const Pose2& base, sensors::RgbdFrame& frame, int first_row,
                          int rows) override;
  /// Fills rgb and the rest of depth of a frame from the last capture_depth_rows(), which the
  /// framebuffer still holds; false for any other frame.
  bool complete(sensors::RgbdFrame& frame) override;
  /// Draws the frame and flushes, so llvmpipe's threads render it while the caller goes on.
  void begin(const Pose2& base) override;
  /// Waits for the frame begun last and reads back what capture_depth_rows() reads.
  void finish_depth_rows(sensors::RgbdFrame& frame, int first_row, int rows) override;
  /// Waits for the frame begun last and reads all of it back, as capture() does.
  void finish(sensors::RgbdFrame& frame);

  /// The camera it renders for.
  const sensors::CameraModel& camera() const { return camera_; }
  /// Lights the frames from a lamp at the camera (kinect.rgb shading; SceneRenderer::draw).
  void set_shaded(bool shaded) { shaded_ = shaded; }
  bool shaded() const { return shaded_; }

 private:
  /// Draws the Kinect's view of a base at `base` into target_.
  void draw(const Pose2& base);
  /// Reads target_'s RGBA back into rgba_ and sizes frame.
  void read_color(sensors::RgbdFrame& frame);
  /// frame.rgb from rgba_, flipped to top row first.
  void to_rgb(sensors::RgbdFrame& frame) const;
  /// frame.grey from rgba_, flipped to top row first.
  void to_grey(sensors::RgbdFrame& frame) const;
  /// Converts depth rows [first_row, first_row + rows) from linear depth to the Kinect's.
  void to_kinect_depth(sensors::RgbdFrame& frame, int first_row, int rows) const;

  const SceneRenderer& scene_;
  sensors::CameraModel camera_;
  Framebuffer target_;
  std::vector<std::uint8_t> rgba_;  ///< the last frame's colour as read back, bottom row first
  std::uint64_t serial_ = 0;        ///< draws so far: the framebuffer holds draw number serial_
  bool rows_only_ = false;          ///< draw serial_ was read back only in part
  bool shaded_ = false;
};

}  // namespace sar::render
