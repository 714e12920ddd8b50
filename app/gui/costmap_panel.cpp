#include "app/gui/costmap_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <imgui.h>

#include "app/gui/palette.h"
#include "engine/mapping/costmap.h"

namespace sar::gui {
namespace {

void put(std::uint8_t* p, ImU32 c) {
  p[0] = static_cast<std::uint8_t>(c & 0xff);
  p[1] = static_cast<std::uint8_t>((c >> 8) & 0xff);
  p[2] = static_cast<std::uint8_t>((c >> 16) & 0xff);
}

}  // namespace

CostmapPanel::CostmapPanel(const UiContext& ui) : grid_(ui.scene.config.mapping), texture_(true) {}

void CostmapPanel::upload(const Snapshot& s) {
  const mapping::GridGeometry& g = s.map_geometry;
  if (g.cells() == 0 || s.map_cells.size() != static_cast<std::size_t>(g.cells())) return;
  rgb_.resize(static_cast<std::size_t>(g.cells()) * 3);
  // Only the grid rows whose cells or frontier marks changed are rebuilt and uploaded.
  RowSpan span = rows_.update(s.map_cells, g.width, g.height);
  for (const Eigen::Vector2i& c : frontier_)
    if (g.contains(c.x(), c.y())) span.add(c.y());
  for (const Eigen::Vector2i& c : s.frontier_cells)
    if (g.contains(c.x(), c.y())) span.add(c.y());
  frontier_ = s.frontier_cells;
  if (span.empty()) return;
  for (int y = span.first; y < span.last; ++y) {
    const int row = g.height - 1 - y;  // north up
    for (int x = 0; x < g.width; ++x) {
      const std::uint8_t v = s.map_cells[static_cast<std::size_t>(g.index(x, y))];
      put(&rgb_[(static_cast<std::size_t>(row) * g.width + x) * 3],
          v == mapping::Costmap::kFree     ? palette::kFree
          : v == mapping::Costmap::kLethal ? palette::kLethal
                                           : palette::kUnknown);
    }
  }
  for (const Eigen::Vector2i& c : s.frontier_cells)
    if (g.contains(c.x(), c.y()))
      put(&rgb_[(static_cast<std::size_t>(g.height - 1 - c.y()) * g.width + c.x()) * 3],
          palette::kFrontier);
  const RowSpan image = span.flipped(g.height);
  texture_.upload_rows(g.width, g.height, 3, rgb_.data(), image.first, image.last - image.first);
}

void CostmapPanel::update_texture(const Snapshot& s, UiContext& ui) {
  if (s.version == version_) return;
  const FrameProfile::Scope timed(ui.profile, FrameStage::PanelTextures);
  upload(s);
  version_ = s.version;
}

void CostmapPanel::draw(const Rect& r, const Snapshot& s, UiContext& /*ui*/) {
  char title[64];
  std::snprintf(title, sizeof title, "Cost map: coverage %.1f %%###costmap", 100.0 * s.coverage);
  if (begin_panel(title, r, ImGuiWindowFlags_NoScrollbar)) {
    const mapping::GridGeometry& g = s.map_geometry;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float legend_h = ImGui::GetTextLineHeightWithSpacing() *
                           (s.mode == Mode::Frontier || s.mode == Mode::Search ? 2.0f : 1.0f);
    const float side = std::max(16.0f, std::min(avail.x, avail.y - legend_h));
    // The map keeps its aspect ratio inside the side x side square (a 40 x 20 m world is drawn
    // twice as wide as high, not stretched).
    const double span_x = g.width * g.resolution, span_y = g.height * g.resolution;
    const double longest = std::max(span_x, span_y);
    const float map_w = g.cells() > 0 ? side * static_cast<float>(span_x / longest) : side;
    const float map_h = g.cells() > 0 ? side * static_cast<float>(span_y / longest) : side;
    ImVec2 p0 = ImGui::GetCursorScreenPos();
    p0.x += (avail.x - map_w) / 2.0f;
    p0.y += (side - map_h) / 2.0f;
    if (texture_.width() > 0 && g.cells() > 0) {
      ImDrawList* dl = ImGui::GetWindowDrawList();
      dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_.id())), p0,
                   ImVec2(p0.x + map_w, p0.y + map_h));
      auto at = [&](double x, double y) {
        return ImVec2(p0.x + static_cast<float>((x - g.origin.x()) / span_x) * map_w,
                      p0.y + static_cast<float>(1.0 - (y - g.origin.y()) / span_y) * map_h);
      };
      dl->PushClipRect(p0, ImVec2(p0.x + map_w, p0.y + map_h), true);
      // Exploration grid: every cell outlined in the sensing colour, the exploring ring's outer
      // edge in its own.
      const Eigen::Vector2d robot = s.observation.pose.position();
      for (int row = 0; row < mapping::ExplorationGrid::kCells; ++row)
        for (int col = 0; col < mapping::ExplorationGrid::kCells; ++col) {
          if (row == 2 && col == 2) continue;
          const Eigen::AlignedBox2d b = grid_.cell_box(robot, {row, col});
          dl->AddRect(at(b.min().x(), b.max().y()), at(b.max().x(), b.min().y()), palette::kGrid);
        }
      const Eigen::AlignedBox2d outer(grid_.cell_box(robot, {4, 0}).min(),
                                      grid_.cell_box(robot, {0, 4}).max());
      const Eigen::AlignedBox2d inner(grid_.cell_box(robot, {3, 1}).min(),
                                      grid_.cell_box(robot, {1, 3}).max());
      dl->AddRect(at(outer.min().x(), outer.max().y()), at(outer.max().x(), outer.min().y()),
                  palette::kSensing, 0, 0, 1.5f);
      dl->AddRect(at(inner.min().x(), inner.max().y()), at(inner.max().x(), inner.min().y()),
                  palette::kExploring, 0, 0, 1.5f);
      if (s.trail.size() > 1) {
        std::vector<ImVec2> pts;
        pts.reserve(s.trail.size());
        for (const Eigen::Vector2f& t : s.trail) pts.push_back(at(t.x(), t.y()));
        dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), palette::kTrail, 0, 1.5f);
      }
      if (!s.plan.empty()) {
        std::vector<ImVec2> pts;
        for (const Eigen::Vector2i& p : s.plan) {
          const Eigen::Vector2d w = g.cell_center(p.x(), p.y());
          pts.push_back(at(w.x(), w.y()));
        }
        dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), palette::kFrontier, 0, 2.0f);
      }
      if (s.goal) {
        const Eigen::Vector2d w = g.cell_center(s.goal->x(), s.goal->y());
        const ImVec2 q = at(w.x(), w.y());
        dl->AddLine(ImVec2(q.x - 5, q.y - 5), ImVec2(q.x + 5, q.y + 5), palette::kFrontier, 2.0f);
        dl->AddLine(ImVec2(q.x - 5, q.y + 5), ImVec2(q.x + 5, q.y - 5), palette::kFrontier, 2.0f);
      }
      if (!s.candidates.empty()) {
        // The searcher's candidate goals coloured by value, low to high over those shown; the
        // chosen one larger, outlined, and drawn last so that it stays on top.
        double lo = s.candidates.front().value, hi = lo;
        for (const GoalCandidate& gc : s.candidates) {
          lo = std::min(lo, gc.value);
          hi = std::max(hi, gc.value);
        }
        auto shade = [lo, hi](double v) {
          return palette::goal_value(hi - lo > 1e-12 ? (v - lo) / (hi - lo) : 0.5);
        };
        const GoalCandidate* chosen = nullptr;
        for (const GoalCandidate& gc : s.candidates) {
          if (gc.chosen) chosen = &gc;
          if (gc.chosen) continue;
          const ImVec2 q = at(gc.position.x(), gc.position.y());
          dl->AddCircleFilled(q, 4.0f, shade(gc.value));
          dl->AddCircle(q, 4.0f, palette::rgba(0, 0, 0, 160), 0, 1.0f);
        }
        if (chosen != nullptr) {
          const ImVec2 q = at(chosen->position.x(), chosen->position.y());
          dl->AddCircleFilled(q, 7.0f, shade(chosen->value));
          dl->AddCircle(q, 8.0f, palette::kGoalChosen, 0, 2.0f);
        }
      }
      const ImVec2 c = at(s.observation.pose.x, s.observation.pose.y);
      const float rad = std::max(3.0f, static_cast<float>(0.176 / span_x) * map_w);
      dl->AddCircleFilled(c, rad, palette::kRobot);
      const Eigen::Vector2d h = s.observation.pose.position() + 0.5 * s.observation.pose.heading();
      dl->AddLine(c, at(h.x(), h.y()), palette::kRobot, 2.0f);
      dl->PopClipRect();
    }
    ImGui::Dummy(ImVec2(avail.x, side));
    const float right = ImGui::GetCursorScreenPos().x + avail.x;
    auto swatch = [right](ImU32 col, const char* label) {
      const float sz = ImGui::GetTextLineHeight() - 2;
      if (ImGui::GetCursorScreenPos().x + sz + 3 + ImGui::CalcTextSize(label).x > right)
        ImGui::NewLine();
      const ImVec2 p = ImGui::GetCursorScreenPos();
      ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + 1),
                                                ImVec2(p.x + sz, p.y + 1 + sz), col);
      ImGui::Dummy(ImVec2(sz, sz));
      ImGui::SameLine(0, 3);
      ImGui::TextUnformatted(label);
      ImGui::SameLine();
    };
    swatch(palette::kUnknown, "unknown");
    swatch(palette::kFree, "free");
    swatch(palette::kLethal, "lethal");
    swatch(palette::kTrail, "trail");
    if (s.mode == Mode::Frontier) swatch(palette::kFrontier, "frontier");
    if (s.mode == Mode::Search) {
      swatch(palette::kFrontier, "path");
      swatch(palette::goal_value(0.0), "goal Q low");
      swatch(palette::goal_value(1.0), "high");
      swatch(palette::kGoalChosen, "chosen");
    }
    ImGui::NewLine();
  }
  ImGui::End();
}

}  // namespace sar::gui
