#pragma once
/// KinectPanel: the Kinect's RGB with the detected tags outlined and labelled (id, role, pair,
/// valid), and its colour-mapped depth. With rendered sensors it shows the sensor's own frame;
/// with geometric sensors (which draw no images) it renders a preview at the robot's pose on the
/// UI thread, so the panel always shows what the camera sees.

#include <memory>
#include <vector>

#include "app/gui/layout.h"
#include "app/gui/snapshot.h"
#include "app/gui/ui_context.h"
#include "image/image.h"
#include "render/kinect_renderer.h"
#include "render/scene_renderer.h"
#include "render/texture2d.h"

namespace sar::gui {

/// Kinect RGB and depth; needs the UI's GL context current.
class KinectPanel {
 public:
  /// scene: the UI thread's renderer (not owned); the preview renders at half the Kinect size.
  KinectPanel(const render::SceneRenderer& scene, const UiContext& ui);
  /// Brings the images up to date with the snapshot (the preview's render reads its pixels back,
  /// which waits for the GL work queued before it: GuiApp calls this before any other drawing).
  void update_images(const Snapshot& s, UiContext& ui);
  void draw(const Rect& r, const Snapshot& s, UiContext& ui);

 private:
  void upload(const sensors::RgbdFrame& f, double depth_min, double depth_max);
  void draw_tags(const Snapshot& s, const ImVec2& p0, const ImVec2& size,
                 const UiContext& ui) const;

  sensors::CameraModel preview_camera_;
  render::KinectRenderer preview_;
  sensors::RgbdFrame preview_frame_;
  render::Texture2D rgb_, depth_;
  bool have_ = false;
  bool previewing_ = false;
  long frame_id_ = -1;
  static constexpr Pose2 kNoPose{1e9, 1e9, 0.0};
  Pose2 preview_pose_ = kNoPose;        ///< of the preview begun or shown last
  bool preview_pending_ = false;        ///< a preview was begun and not read back yet
  image::Image depth_rgb_;              ///< the colour-mapped depth, reused
  std::vector<std::uint8_t> half_rgb_;  ///< a sensor frame at half resolution, reused
  std::vector<float> half_depth_;
  /// About the width the panel shows an image at (1280 x 800): frames twice as wide are halved.
  static constexpr int kShownWidth = 320;
};

}  // namespace sar::gui
