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
  if (f.width < 2 * kShownWidth) {
    rgb_.upload(f.width, f.height, 3, f.rgb.data());
    render::colorize_depth(f.depth, f.width, f.height, depth_min, depth_max, depth_rgb_);
  } else {
    // The panel shows the sensor's 640 x 480 at about 250 x 190: half the resolution looks the
    // same (the texture's linear filter skipped texels at full size) and costs a quarter to
    // colour-map and upload. RGB is box-filtered; depth keeps the top-left sample of each 2 x 2,
    // so that a NaN stays a NaN rather than blurring into its neighbours.
    const int w = f.width / 2, h = f.height / 2;
    const std::size_t row = static_cast<std::size_t>(f.width) * 3;
    half_rgb_.resize(static_cast<std::size_t>(w) * h * 3);
    half_depth_.resize(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* a = f.rgb.data() + static_cast<std::size_t>(2 * y) * row;
      const std::uint8_t* b = a + row;
      std::uint8_t* out = half_rgb_.data() + static_cast<std::size_t>(y) * w * 3;
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) {
          const std::size_t i = static_cast<std::size_t>(6 * x + c);
          out[3 * x + c] = static_cast<std::uint8_t>((a[i] + a[i + 3] + b[i] + b[i + 3] + 2) / 4);
        }
      const float* d = f.depth.data() + static_cast<std::size_t>(2 * y) * f.width;
      float* dout = half_depth_.data() + static_cast<std::size_t>(y) * w;
      for (int x = 0; x < w; ++x) dout[x] = d[2 * x];
    }
    rgb_.upload(w, h, 3, half_rgb_.data());
    render::colorize_depth(half_depth_, w, h, depth_min, depth_max, depth_rgb_);
  }
  depth_.upload(depth_rgb_.width, depth_rgb_.height, 3, depth_rgb_.pixels.data());
  have_ = true;
}

void KinectPanel::update_images(const Snapshot& s, UiContext& ui) {
  const FrameProfile::Scope timed(ui.profile, FrameStage::KinectPreview);
  if (s.has_frame) {
    previewing_ = false;
    preview_pending_ = false;
    preview_pose_ = kNoPose;
    if (s.frame_id != frame_id_) {
      upload(s.frame, preview_camera_.depth_min, preview_camera_.depth_max);
      frame_id_ = s.frame_id;
    }
    return;
  }
  previewing_ = true;
  frame_id_ = -1;
  // The preview is pipelined: begun in one frame, read back in the next, so that llvmpipe draws
  // it while the UI builds and draws the rest (a read-back right away waited for it, ~1 ms). The
  // panel shows the robot one UI frame late.
  if (preview_pending_) {
    preview_.finish(preview_frame_);
    upload(preview_frame_, preview_camera_.depth_min, preview_camera_.depth_max);
    preview_pending_ = false;
  }
  const Pose2& pose = s.observation.pose;
  if (pose.x == preview_pose_.x && pose.y == preview_pose_.y && pose.yaw == preview_pose_.yaw)
    return;  // begun or shown already
  preview_.begin(pose);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  preview_pose_ = pose;
  preview_pending_ = true;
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
