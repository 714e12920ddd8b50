#pragma once
/// View3DPanel: the world in 3D (orbit / pan / zoom with the mouse; overview, top-down and
/// follow presets) with the robot, detected tags highlighted, the scan rays, the cost-map on the
/// floor and the robot's trail, rendered into an FBO texture shown with ImGui::Image.

#include <memory>

#include "app/gui/layout.h"
#include "app/gui/row_tracker.h"
#include "app/gui/snapshot.h"
#include "app/gui/ui_context.h"
#include "render/framebuffer.h"
#include "render/orbit_camera.h"
#include "render/overlay_renderer.h"
#include "render/scene_renderer.h"
#include "render/texture2d.h"

namespace sar::gui {

/// The 3D view; needs the UI's GL context current.
class View3DPanel {
 public:
  /// scene: the UI thread's renderer of the world (not owned).
  View3DPanel(const render::SceneRenderer& scene, const world::World& world);
  /// Brings the floor's cost-map texture up to date (before any drawing, like CostmapPanel's).
  void update_texture(const Snapshot& s, UiContext& ui);
  void draw(const Rect& r, const Snapshot& s, UiContext& ui);

 private:
  void toolbar(const Snapshot& s);
  void handle_mouse(const Snapshot& s);
  void render(int width, int height, const Snapshot& s, UiContext& ui);
  void upload_costmap(const Snapshot& s);

  const render::SceneRenderer& scene_;
  const world::World& world_;
  render::OverlayRenderer overlay_;
  render::Texture2D costmap_;
  std::unique_ptr<render::Framebuffer> target_;
  render::OrbitCamera camera_;
  bool follow_ = false;
  double follow_yaw_ = 0.0;  ///< camera yaw relative to the robot's heading while following
  bool show_map_ = true, show_scan_ = true, show_trail_ = true;
  std::uint64_t costmap_version_ = 0;
  std::vector<std::uint8_t> rgba_;
  RowTracker rows_;  ///< the map's rows as last uploaded
  std::vector<render::OverlayVertex> lines_, triangles_;
};

}  // namespace sar::gui
