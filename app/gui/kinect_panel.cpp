#include "app/gui/kinect_panel.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include <imgui.h>

#include "app/gui/palette.h"
#include "engine/sensors/camera_effects.h"
#include "render/depth_colormap.h"

namespace sar::gui {

KinectPanel::KinectPanel(const render::SceneRenderer& scene, const UiContext& ui)
    : preview_camera_(sensors::CameraModel::from_config(
          ui.scene.config.kinect, ui.camera.intrinsics.width / 2, ui.camera.intrinsics.height / 2)),
      preview_(scene, preview_camera_) {
  preview_.set_shaded(sensors::resolve_rgb_effects(ui.scene.config.kinect_rgb).shading);
}

void KinectPanel::upload(const sensors::RgbdFrame& f, double depth_min, double depth_max) {
  rgb_.upload(f.width, f.height, 3, f.rgb.data());
  const image::Image d = render::colorize_depth(f.depth, f.width, f.height, depth_min, depth_max);
  depth_.upload(d.width, d.height, 3, d.pixels.data());
  have_ = true;
}

void KinectPanel::update_images(const Snapshot& s) {
  if (s.has_frame) {
    previewing_ = false;
    if (s.frame_id != frame_id_) {
      upload(s.frame, preview_camera_.depth_min, preview_camera_.depth_max);
      frame_id_ = s.frame_id;
    }
    return;
  }
  previewing_ = true;
  frame_id_ = -1;
  if (have_ && s.observation.pose.x == preview_pose_.x && s.observation.pose.y == preview_pose_.y &&
      s.observation.pose.yaw == preview_pose_.yaw)
    return;
  preview_.capture(s.observation.pose, preview_frame_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  upload(preview_frame_, preview_camera_.depth_min, preview_camera_.depth_max);
  preview_pose_ = s.observation.pose;
}

void KinectPanel::draw_tags(const Snapshot& s, const ImVec2& p0, const ImVec2& size,
                            const UiContext& ui) const {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  // Detections are in the sensor camera's pixels (OpenCV centres: +0.5 to reach the image's edges).
  const float kx = size.x / static_cast<float>(ui.camera.intrinsics.width);
  const float ky = size.y / static_cast<float>(ui.camera.intrinsics.height);
  auto at = [&](const Eigen::Vector2d& px) {
    return ImVec2(p0.x + (static_cast<float>(px.x()) + 0.5f) * kx,
                  p0.y + (static_cast<float>(px.y()) + 0.5f) * ky);
  };
  dl->PushClipRect(p0, ImVec2(p0.x + size.x, p0.y + size.y), true);
  std::vector<ImVec4> placed;  // label boxes so far: a label that would overlap one moves down
  for (const sensors::TagDetection& d : s.frame_tags) {
    const bool valid = d.pair >= 0 && ui.scene.world.pairs[static_cast<std::size_t>(d.pair)].valid;
    const ImU32 col = palette::tag_color(d.pair, valid);
    ImVec2 pts[4];
    float top = 1e9f, left = 1e9f;
    for (int i = 0; i < 4; ++i) {
      pts[i] = at(d.corners_px[static_cast<std::size_t>(i)]);
      top = std::min(top, pts[i].y);
      left = std::min(left, pts[i].x);
    }
    dl->AddPolyline(pts, 4, col, ImDrawFlags_Closed, 2.0f);
    char label[64];
    if (d.pair >= 0)
      std::snprintf(label, sizeof label, "%d %s p%d %s", d.id, world::role_name(d.role), d.pair,
                    valid ? "valid" : "invalid");
    else
      std::snprintf(label, sizeof label, "%d unpaired", d.id);
    const ImVec2 ts = ImGui::CalcTextSize(label);
    ImVec2 tp(std::clamp(left, p0.x, p0.x + size.x - ts.x), std::max(p0.y, top - ts.y - 2));
    for (bool moved = true; moved;) {
      moved = false;
      for (const ImVec4& b : placed)
        if (tp.x < b.z && tp.x + ts.x > b.x && tp.y < b.w && tp.y + ts.y > b.y) {
          tp.y = b.w;
          moved = true;
        }
    }
    placed.emplace_back(tp.x, tp.y, tp.x + ts.x, tp.y + ts.y);
    dl->AddRectFilled(ImVec2(tp.x - 1, tp.y), ImVec2(tp.x + ts.x + 1, tp.y + ts.y),
                      IM_COL32(0, 0, 0, 170));
    dl->AddText(tp, col, label);
  }
  dl->PopClipRect();
}

void KinectPanel::draw(const Rect& r, const Snapshot& s, UiContext& ui) {
  if (begin_panel("Kinect", r, ImGuiWindowFlags_NoScrollbar)) {
    update_images(s);
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float line = ImGui::GetTextLineHeightWithSpacing();
    float w = (avail.x - spacing) / 2.0f;
    float h = w * 3.0f / 4.0f;
    if (h > avail.y - line) {
      h = avail.y - line;
      w = h * 4.0f / 3.0f;
    }
    ImGui::Text("RGB %s", previewing_ ? "(preview: geometric sensors)" : "(sensor frame)");
    ImGui::SameLine(w + spacing + ImGui::GetStyle().WindowPadding.x);
    ImGui::Text("depth %.2f-%.0f m, black: none", ui.camera.depth_min, ui.camera.depth_max);
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    if (have_) {
      ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(rgb_.id())),
                   ImVec2(w, h));
      ImGui::SameLine();
      ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(depth_.id())),
                   ImVec2(w, h));
      draw_tags(s, p0, ImVec2(w, h), ui);
    }
  }
  ImGui::End();
}

}  // namespace sar::gui
