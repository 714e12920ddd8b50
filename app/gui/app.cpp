#include "app/gui/app.h"

#include <chrono>

#include <imgui.h>

#include "app/gui/controls_panel.h"
#include "app/gui/costmap_panel.h"
#include "app/gui/detections_panel.h"
#include "app/gui/exploration_panel.h"
#include "app/gui/kinect_panel.h"
#include "app/gui/layout.h"
#include "app/gui/plots_panel.h"
#include "app/gui/qvalues_panel.h"
#include "app/gui/scan_panel.h"
#include "app/gui/status_bar.h"
#include "app/gui/view3d_panel.h"
#include "render/scene_renderer.h"

namespace sar::gui {

void configure_imgui() {
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is fixed; nothing to remember between runs
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.WindowBorderSize = 1.0f;
  style.WindowPadding = ImVec2(6, 5);
  style.FramePadding = ImVec2(5, 2);
  style.ItemSpacing = ImVec2(6, 3);
  style.ScrollbarSize = 10.0f;
  // Opaque, so that the UI target's clear (ui_target.cpp) is the panels' background exactly.
  style.Colors[ImGuiCol_WindowBg].w = 1.0f;
}

GuiApp::GuiApp(const app::Scene& scene, CommandQueue& queue, SnapshotBuffer& snapshots,
               const AppSettings& settings)
    : ui_{scene, sensors::CameraModel::from_config(scene.config.kinect), queue, settings.headless,
          FrameProfile(settings.sync_frame_profile)},
      snapshots_(snapshots),
      scene_(std::make_unique<render::SceneRenderer>(scene.world, scene.config.robot, ui_.camera)),
      controls_(std::make_unique<ControlsPanel>(settings.seed, settings.checkpoint)),
      view3d_(std::make_unique<View3DPanel>(*scene_, scene.world)),
      kinect_(std::make_unique<KinectPanel>(*scene_, ui_)),
      costmap_(std::make_unique<CostmapPanel>(ui_)) {}

GuiApp::~GuiApp() = default;

bool GuiApp::refresh() { return snapshots_.acquire(snapshot_); }

bool GuiApp::take_screenshot_request() {
  const bool r = ui_.screenshot_requested;
  ui_.screenshot_requested = false;
  return r;
}

void GuiApp::teleop(sim::Action a) { ui_.send(cmd::Teleop{a}); }

void GuiApp::on_key(Key key) {
  if (ImGui::GetIO().WantTextInput) return;
  switch (key) {
    case Key::Space:
      ui_.send(cmd::TogglePause{});
      break;
    case Key::N:
      ui_.send(cmd::Step{});
      break;
    case Key::R:
      ui_.send(cmd::ResetEpisode{});
      break;
    case Key::P:
    case Key::F12:
      ui_.screenshot_requested = true;
      break;
    case Key::Escape:
      ui_.quit_requested = true;
      break;
    case Key::Up:
    case Key::W:
      teleop(sim::Action::Forward);
      break;
    case Key::Left:
    case Key::A:
      teleop(sim::Action::L30);
      break;
    case Key::Right:
    case Key::D:
      teleop(sim::Action::R30);
      break;
    case Key::Q:
      teleop(sim::Action::L15);
      break;
    case Key::E:
      teleop(sim::Action::R15);
      break;
    case Key::Down:
    case Key::S:  // no reverse gear: turn around in two quarter turns
      teleop(sim::Action::L90);
      teleop(sim::Action::L90);
      break;
  }
}

void GuiApp::frame(float width, float height, double ui_fps) {
  const auto start = FrameProfile::Clock::now();
  refresh();
  ImGui::NewFrame();
  const Snapshot& s = snapshot_;
  const Layout l = layout_for(width, height);
  if (s.fatal || s.version == 0) {
    begin_panel("sar gui", Rect{0, 0, width, height});
    if (!s.fatal)
      ImGui::TextUnformatted("starting the simulation...");
    else
      ImGui::TextWrapped("error: %s", s.fatal_message.c_str());
    ImGui::End();
  } else {
    // Textures first: an upload after GL work was queued waits for that work (llvmpipe).
    kinect_->update_images(s, ui_);
    costmap_->update_texture(s, ui_);
    view3d_->update_texture(s, ui_);
    controls_->draw(l.controls, s, ui_);
    draw_qvalues_panel(l.qvalues, s);
    view3d_->draw(l.view3d, s, ui_);
    draw_plots_panel(l.plots, s);
    kinect_->draw(l.kinect, s, ui_);
    costmap_->draw(l.costmap, s, ui_);
    draw_scan_panel(l.scan, s, ui_);
    draw_exploration_panel(l.exploration, s, ui_);
    draw_detections_panel(l.detections, s, ui_);
    draw_status_bar(l.status, s, ui_, ui_fps);
  }
  ImGui::Render();
  ui_.profile.set_ui_total(
      std::chrono::duration<double, std::milli>(FrameProfile::Clock::now() - start).count());
}

}  // namespace sar::gui
