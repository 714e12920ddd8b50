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
  /// What the rendered sensors read: only `parts` is drawn (each part under its own scissor
  /// box: the scan band and the grey rects, which llvmpipe then rasterises alone) and read back.
  /// Inside them the pixels are those of a whole frame. rgb and the rest wait for complete(),
  /// which can fill them only when the frame was drawn whole (parts.whole_grey); a frame drawn
  /// in parts has to be captured again.
  void capture_parts(const Pose2& base, sensors::RgbdFrame& frame,
                     const sensors::FrameParts& parts) override;
  /// Fills rgb and the rest of depth of the frame from the last capture_parts(), when the
  /// framebuffer still holds it whole; false for any other frame.
  bool complete(sensors::RgbdFrame& frame) override;
  /// Draws the parts of a frame and flushes, so llvmpipe's threads render it while the caller
  /// goes on; finish_parts() reads them back.
  void begin(const Pose2& base, const sensors::FrameParts& parts) override;
  /// Waits for the frame begun last and reads back what capture_parts() reads.
  void finish_parts(sensors::RgbdFrame& frame) override;
  /// Draws a whole frame and flushes; finish() reads all of it back, as capture() does.
  void begin(const Pose2& base);
  /// Waits for the whole frame begun last and reads all of it back.
  void finish(sensors::RgbdFrame& frame);

  /// The camera it renders for.
  const sensors::CameraModel& camera() const { return camera_; }
  /// Lights the frames from a lamp at the camera (kinect.rgb shading; SceneRenderer::draw).
  void set_shaded(bool shaded) { shaded_ = shaded; }
  bool shaded() const { return shaded_; }

 private:
  /// Draws the Kinect's view of a base at `base` into target_: whole (parts null or whole_grey),
  /// else only the scan band and the grey rects.
  void draw(const Pose2& base, const sensors::FrameParts* parts);
  /// Sizes frame and marks it as draw serial_.
  void size(sensors::RgbdFrame& frame) const;
  /// frame.rgb from rgba_ (the whole colour read back), flipped to top row first.
  void to_rgb(sensors::RgbdFrame& frame) const;
  /// frame.grey of the whole frame from rgba_, flipped to top row first.
  void to_grey(sensors::RgbdFrame& frame) const;
  /// frame.grey inside each of the rects, read back from the target.
  void read_grey_rects(sensors::RgbdFrame& frame, const std::vector<sensors::PixelRect>& rects);
  /// Converts depth rows [first_row, first_row + rows) from linear depth to the Kinect's.
  void to_kinect_depth(sensors::RgbdFrame& frame, int first_row, int rows) const;

  const SceneRenderer& scene_;
  sensors::CameraModel camera_;
  Framebuffer target_;
  std::vector<std::uint8_t> rgba_;  ///< the last frame's colour as read back, bottom row first
  std::uint64_t serial_ = 0;        ///< draws so far: the framebuffer holds draw number serial_
  bool drawn_whole_ = false;        ///< draw serial_ covered the whole frame
  bool read_in_part_ = false;       ///< draw serial_ was read back only in part
  sensors::FrameParts parts_;       ///< what draw serial_ drew, when not whole
  std::vector<sensors::PixelRect> scissors_;  ///< disjoint boxes of the parts of draw serial_
  std::vector<std::uint8_t> rect_rgba_;       ///< one grey rect's colour as read back
  bool shaded_ = false;
};

}  // namespace sar::render
