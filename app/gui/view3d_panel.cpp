#include "app/gui/view3d_panel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <imgui.h>

#include "engine/mapping/costmap.h"

namespace sar::gui {
namespace {

using render::OverlayRenderer;

const Eigen::Vector4f kRayColor{1.0f, 0.35f, 0.3f, 0.35f};
const Eigen::Vector4f kNoReturnColor{1.0f, 0.6f, 0.6f, 0.15f};
const Eigen::Vector4f kHitColor{1.0f, 0.2f, 0.15f, 1.0f};
const Eigen::Vector4f kTrailColor{0.9f, 0.35f, 0.9f, 0.95f};
const Eigen::Vector4f kValidColor{0.31f, 0.86f, 0.39f, 1.0f};
const Eigen::Vector4f kInvalidColor{1.0f, 0.59f, 0.16f, 1.0f};
const Eigen::Vector4f kUnpairedColor{0.67f, 0.67f, 0.67f, 1.0f};

void quad(std::vector<render::OverlayVertex>& out, const Eigen::Vector3d& a,
          const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
          const Eigen::Vector4f& color) {
  for (const Eigen::Vector3d* p : {&a, &b, &c, &a, &c, &d})
    out.push_back(OverlayRenderer::vertex(*p, color));
}

/// A frame around a tag's printed square, in its plane and a little in front of it.
void tag_frame(std::vector<render::OverlayVertex>& out, const world::Tag& tag,
               const Eigen::Vector4f& color) {
  const auto c = tag.corners();  // TL, TR, BR, BL
  const Eigen::Vector3d n(tag.normal.x(), tag.normal.y(), 0.0);
  const Eigen::Vector3d centre = tag.center + 0.01 * n;
  std::array<Eigen::Vector3d, 4> inner, outer;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = c[static_cast<std::size_t>(i)] + 0.01 * n;
    inner[static_cast<std::size_t>(i)] = p;
    outer[static_cast<std::size_t>(i)] = centre + 1.25 * (p - centre);
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t j = (i + 1) % 4;
    quad(out, inner[i], outer[i], outer[j], inner[j], color);
  }
}

}  // namespace

View3DPanel::View3DPanel(const render::SceneRenderer& scene, const world::World& world)
    : scene_(scene), world_(world), costmap_(true), camera_(render::OrbitCamera::overview(world)) {}

void View3DPanel::toolbar(const Snapshot& s) {
  if (ImGui::SmallButton("Overview")) {
    follow_ = false;
    camera_ = render::OrbitCamera::overview(world_);
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("Top-down")) {
    follow_ = false;
    camera_ = render::OrbitCamera::top_down(world_);
  }
  ImGui::SameLine();
  if (ImGui::SmallButton(follow_ ? "Following" : "Follow robot")) {
    follow_ = !follow_;
    if (follow_) {
      camera_ = render::OrbitCamera::chase(s.observation.pose);
      follow_yaw_ = kPi;
    }
  }
  ImGui::SameLine();
  ImGui::Checkbox("map", &show_map_);
  ImGui::SameLine();
  ImGui::Checkbox("scan", &show_scan_);
  ImGui::SameLine();
  ImGui::Checkbox("trail", &show_trail_);
}

void View3DPanel::handle_mouse(const Snapshot& s) {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 size = ImGui::GetItemRectSize();
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
    const double dyaw = -0.008 * static_cast<double>(io.MouseDelta.x);
    const double dpitch = 0.008 * static_cast<double>(io.MouseDelta.y);
    camera_.orbit(dyaw, dpitch);
    if (follow_) follow_yaw_ = wrap_angle(follow_yaw_ + dyaw);
  }
  const bool pan = ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) ||
                   ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f);
  if (ImGui::IsItemActive() && pan) {
    follow_ = false;
    camera_.pan(-io.MouseDelta.x / std::max(1.0f, size.y),
                io.MouseDelta.y / std::max(1.0f, size.y));
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) camera_.zoom(std::pow(0.88, io.MouseWheel));
  if (follow_) {
    camera_.target = Eigen::Vector3d(s.observation.pose.x, s.observation.pose.y, 0.3);
    camera_.yaw = wrap_angle(s.observation.pose.yaw + follow_yaw_);
  }
}

void View3DPanel::upload_costmap(const Snapshot& s) {
  const mapping::GridGeometry& g = s.map_geometry;
  if (s.map_cells.size() != static_cast<std::size_t>(g.cells()) || g.cells() == 0) return;
  rgba_.resize(static_cast<std::size_t>(g.cells()) * 4);
  // Only the grid rows whose cells changed are rebuilt and uploaded.
  const RowSpan span = rows_.update(s.map_cells, g.width, g.height);
  if (span.empty()) return;
  for (int y = span.first; y < span.last; ++y) {
    const int row = g.height - 1 - y;  // image row 0 is the north edge
    for (int x = 0; x < g.width; ++x) {
      const std::uint8_t v = s.map_cells[static_cast<std::size_t>(g.index(x, y))];
      std::uint8_t* p = &rgba_[(static_cast<std::size_t>(row) * g.width + x) * 4];
      if (v == mapping::Costmap::kFree) {
        p[0] = 70, p[1] = 200, p[2] = 120, p[3] = 80;
      } else if (v == mapping::Costmap::kLethal) {
        p[0] = 235, p[1] = 45, p[2] = 45, p[3] = 230;
      } else {
        p[0] = p[1] = p[2] = p[3] = 0;
      }
    }
  }
  const RowSpan image = span.flipped(g.height);
  costmap_.upload_rows(g.width, g.height, 4, rgba_.data(), image.first, image.last - image.first);
}

void View3DPanel::update_texture(const Snapshot& s, UiContext& ui) {
  if (s.version == costmap_version_) return;
  const FrameProfile::Scope timed(ui.profile, FrameStage::PanelTextures);
  upload_costmap(s);
  costmap_version_ = s.version;
}

void View3DPanel::render(int width, int height, const Snapshot& s, UiContext& ui) {
  const FrameProfile::Scope timed(ui.profile, FrameStage::View3D);
  if (!target_ || target_->width() != width || target_->height() != height)
    target_ = std::make_unique<render::Framebuffer>(width, height);
  const render::ViewCamera cam = camera_.camera(width, height);
  target_->begin(0.16f, 0.17f, 0.20f);
  // Lit from a lamp at the eye that reaches the orbit's target: faces turned away read darker,
  // so walls, boxes and the robot stand out from each other.
  scene_.draw(cam, s.observation.pose, false, true, static_cast<float>(camera_.distance));

  if (show_map_ && costmap_.width() > 0) {
    const mapping::GridGeometry& g = s.map_geometry;
    const Eigen::AlignedBox2d box(g.origin,
                                  g.origin + g.resolution * Eigen::Vector2d(g.width, g.height));
    overlay_.floor_image(cam, costmap_.id(), box, 0.004f);
  }
  lines_.clear();
  triangles_.clear();
  if (show_trail_)
    for (std::size_t i = 1; i < s.trail.size(); ++i) {
      lines_.push_back(
          OverlayRenderer::vertex({s.trail[i - 1].x(), s.trail[i - 1].y(), 0.02}, kTrailColor));
      lines_.push_back(
          OverlayRenderer::vertex({s.trail[i].x(), s.trail[i].y(), 0.02}, kTrailColor));
    }
  if (show_scan_ && !s.observation.scan.ranges.empty()) {
    const Eigen::Vector3d o = ui.camera.world_from_optical(s.observation.pose).translation();
    auto end = [&](std::size_t i, double r) {
      const double a = s.observation.pose.yaw + s.observation.scan.bearings[i];
      return Eigen::Vector3d(o.x() + r * std::cos(a), o.y() + r * std::sin(a), o.z());
    };
    const std::size_t n =
        std::min(s.observation.scan.ranges.size(), s.observation.scan.bearings.size());
    // Rays to the returns; +inf (nothing within range_max) faintly to range_max; -inf (a surface
    // nearer than range_min, REP 117) a solid stub to range_min.
    for (std::size_t i = 0; i < n; i += 8) {
      const float r = s.observation.scan.ranges[i];
      const double len = std::isfinite(r) ? static_cast<double>(r)
                         : r > 0          ? s.observation.scan.range_max
                                          : s.observation.scan.range_min;
      const Eigen::Vector4f& c = std::isfinite(r) ? kRayColor : r > 0 ? kNoReturnColor : kHitColor;
      lines_.push_back(OverlayRenderer::vertex(o, c));
      lines_.push_back(OverlayRenderer::vertex(end(i, len), c));
    }
    // The scan's outline: consecutive finite returns that lie on one surface.
    for (std::size_t i = 1; i < n; ++i) {
      const float a = s.observation.scan.ranges[i - 1], b = s.observation.scan.ranges[i];
      if (!std::isfinite(a) || !std::isfinite(b) || std::abs(a - b) > 0.25f) continue;
      lines_.push_back(OverlayRenderer::vertex(end(i - 1, a), kHitColor));
      lines_.push_back(OverlayRenderer::vertex(end(i, b), kHitColor));
    }
  }
  for (const sensors::TagDetection& d : s.observation.tags) {
    const world::Tag* t = world_.find_tag(d.id);
    if (t == nullptr) continue;
    const bool valid = d.pair >= 0 && world_.pairs[static_cast<std::size_t>(d.pair)].valid;
    tag_frame(triangles_, *t, d.pair < 0 ? kUnpairedColor : valid ? kValidColor : kInvalidColor);
  }
  overlay_.triangles(cam, triangles_);
  overlay_.lines(cam, lines_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void View3DPanel::draw(const Rect& r, const Snapshot& s, UiContext& ui) {
  if (begin_panel("World 3D", r,
                  ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    toolbar(s);
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const int w = std::max(16, static_cast<int>(avail.x)),
              h = std::max(16, static_cast<int>(avail.y));
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##view3d", ImVec2(static_cast<float>(w), static_cast<float>(h)),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    handle_mouse(s);
    render(w, h, s, ui);
    // FBO textures are bottom-up: flip v.
    ImGui::GetWindowDrawList()->AddImage(
        reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(target_->color_texture())), p0,
        ImVec2(p0.x + static_cast<float>(w), p0.y + static_cast<float>(h)), ImVec2(0, 1),
        ImVec2(1, 0));
    ImGui::GetWindowDrawList()->AddText(ImVec2(p0.x + 6, p0.y + static_cast<float>(h) - 18),
                                        IM_COL32(220, 220, 220, 200),
                                        "drag: orbit, right-drag: pan, wheel: zoom");
  }
  ImGui::End();
}

}  // namespace sar::gui
