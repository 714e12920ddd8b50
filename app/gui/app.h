#pragma once
/// GuiApp: the trainer's user interface — every panel in its fixed place, fed from the latest
/// Snapshot and talking to the worker through the CommandQueue. It knows neither GLFW nor EGL:
/// a host (window or headless) gives it a current GL context, ImGui's backends and the frames.

#include <memory>
#include <optional>
#include <string>

#include "app/common/scene.h"
#include "app/gui/command_queue.h"
#include "app/gui/keys.h"
#include "app/gui/snapshot.h"
#include "app/gui/snapshot_buffer.h"
#include "app/gui/ui_context.h"

namespace sar::render {
class SceneRenderer;
}

namespace sar::gui {

class ControlsPanel;
class View3DPanel;
class KinectPanel;
class CostmapPanel;

/// How the UI starts.
struct AppSettings {
  bool headless = false;
  std::uint64_t seed = 1;
  std::string checkpoint = "gui.ckpt";  ///< the controls' checkpoint path
  bool sync_frame_profile = false;      ///< glFinish() after each GL stage (frame_profile.h)
};

/// The UI; construct and use on the thread whose GL context is current.
class GuiApp {
 public:
  GuiApp(const app::Scene& scene, CommandQueue& queue, SnapshotBuffer& snapshots,
         const AppSettings& settings);
  ~GuiApp();
  GuiApp(const GuiApp&) = delete;
  GuiApp& operator=(const GuiApp&) = delete;

  /// Takes the worker's latest snapshot, if there is a newer one; true when it did.
  bool refresh();
  /// The snapshot being shown.
  const Snapshot& snapshot() const { return snapshot_; }

  /// Builds one ImGui frame for a width x height display: ImGui::NewFrame() ... ImGui::Render().
  /// The backends' NewFrame calls come first; ui_fps is shown unless headless.
  void frame(float width, float height, double ui_fps);
  /// A keyboard shortcut (ignored while a text field has the keyboard).
  void on_key(Key key);

  /// True once Esc (or the host) asked to quit.
  bool quit_requested() const { return ui_.quit_requested; }
  /// True once per screenshot asked for by key or button.
  bool take_screenshot_request();
  /// Centres of the Play button and the teleop mode button after the last frame (display pixels).
  ImVec2 play_button() const { return ui_.play_button; }
  ImVec2 teleop_button() const { return ui_.teleop_button; }
  /// Where the frames' time goes; the host times Render and Present, the panels the rest.
  FrameProfile& profile() { return ui_.profile; }

 private:
  void teleop(sim::Action a);

  UiContext ui_;
  SnapshotBuffer& snapshots_;
  Snapshot snapshot_;
  std::unique_ptr<render::SceneRenderer> scene_;
  std::unique_ptr<ControlsPanel> controls_;
  std::unique_ptr<View3DPanel> view3d_;
  std::unique_ptr<KinectPanel> kinect_;
  std::unique_ptr<CostmapPanel> costmap_;
};

/// Dear ImGui settings every host applies: no ini file, the dark style, sizes of the layout.
void configure_imgui();

}  // namespace sar::gui
