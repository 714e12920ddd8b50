#include "app/gui/exploration_panel.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "app/gui/palette.h"
#include "engine/mapping/exploration_grid.h"
#include "render/depth_colormap.h"

namespace sar::gui {
namespace {

/// Heat colour of an unexplored fraction: dark blue (explored) to red (unexplored).
ImU32 heat(double f) {
  std::uint8_t rgb[3];
  render::turbo(0.1 + 0.8 * f, rgb);
  return palette::rgba(rgb[0], rgb[1], rgb[2]);
}

/// Black or white, whichever reads on the background.
ImU32 ink(ImU32 bg) {
  const int r = bg & 0xff, g = (bg >> 8) & 0xff, b = (bg >> 16) & 0xff;
  return (299 * r + 587 * g + 114 * b) / 1000 > 140 ? palette::rgba(0, 0, 0)
                                                    : palette::rgba(255, 255, 255);
}

}  // namespace

void draw_exploration_panel(const Rect& r, const Snapshot& s, const UiContext& ui) {
  if (begin_panel("Exploration grid: unexplored", r, ImGuiWindowFlags_NoScrollbar)) {
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float text_h = 3.0f * ImGui::GetTextLineHeightWithSpacing();
    const float side = std::max(20.0f, std::min(avail.x, avail.y - text_h));
    const float cell = side / mapping::ExplorationGrid::kCells;
    ImVec2 p0 = ImGui::GetCursorScreenPos();
    p0.x += (avail.x - side) / 2.0f;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    auto box = [&](mapping::GridCellRef c) {
      return std::pair(ImVec2(p0.x + c.col * cell, p0.y + c.row * cell),
                       ImVec2(p0.x + (c.col + 1) * cell, p0.y + (c.row + 1) * cell));
    };
    const mapping::ExplorationGrid grid(ui.scene.config.mapping);
    const Eigen::AlignedBox2d& world = ui.scene.world.bounds;
    auto draw_cell = [&](mapping::GridCellRef c, double f, ImU32 ring) {
      const auto [a, b] = box(c);
      const Eigen::AlignedBox2d inside =
          grid.cell_box(s.observation.pose.position(), c).intersection(world);
      if (inside.isEmpty() || inside.volume() < 1e-6) {
        // Wholly outside the world: not unexplored, not an input worth reading (it reads 0).
        dl->AddRectFilled(a, b, palette::rgba(40, 40, 44));
        dl->AddRect(ImVec2(a.x + 1.5f, a.y + 1.5f), ImVec2(b.x - 1.5f, b.y - 1.5f), ring, 0, 0,
                    1.0f);
        const ImVec2 ts = ImGui::CalcTextSize("out");
        dl->AddText(ImVec2(0.5f * (a.x + b.x - ts.x), 0.5f * (a.y + b.y - ts.y)), palette::kDim,
                    "out");
        return;
      }
      const ImU32 bg = heat(f);
      dl->AddRectFilled(a, b, bg);
      dl->AddRect(ImVec2(a.x + 1.5f, a.y + 1.5f), ImVec2(b.x - 1.5f, b.y - 1.5f), ring, 0, 0, 2.5f);
      char t[16];
      std::snprintf(t, sizeof t, "%.2f", f);
      const ImVec2 ts = ImGui::CalcTextSize(t);
      dl->AddText(ImVec2(0.5f * (a.x + b.x - ts.x), 0.5f * (a.y + b.y - ts.y)), ink(bg), t);
    };
    for (std::size_t i = 0; i < mapping::kSensingRing.size(); ++i)
      draw_cell(mapping::kSensingRing[i], s.grid.state.sensing[i], palette::kSensing);
    for (std::size_t i = 0; i < mapping::kExploringRing.size(); ++i)
      draw_cell(mapping::kExploringRing[i], s.grid.state.exploring[i], palette::kExploring);
    const auto [a, b] = box({2, 2});
    dl->AddRectFilled(a, b, palette::rgba(30, 30, 34));
    const ImVec2 c(0.5f * (a.x + b.x), 0.5f * (a.y + b.y));
    dl->AddCircleFilled(c, cell * 0.18f, palette::kRobot);
    const Eigen::Vector2d h = s.observation.pose.heading();
    dl->AddLine(c,
                ImVec2(c.x + cell * 0.4f * static_cast<float>(h.x()),
                       c.y - cell * 0.4f * static_cast<float>(h.y())),
                palette::kRobot, 2.0f);
    dl->AddText(ImVec2(p0.x + 2, p0.y - 1), palette::rgba(255, 255, 255, 160), "N");
    ImGui::Dummy(ImVec2(avail.x, side));
    ImGui::PushStyleColor(ImGuiCol_Text, palette::kExploring);
    ImGui::Text("exploring ring: decrease %+.3f", s.grid.exploring_decrease);
    ImGui::PopStyleColor();
    ImGui::PushStyleColor(ImGuiCol_Text, palette::kSensing);
    ImGui::Text("sensing ring:   increase %+.3f", s.grid.sensing_increase);
    ImGui::PopStyleColor();
    const double cs = ui.scene.config.mapping.grid_cell_size;
    ImGui::TextDisabled("in cells of %.0f m2; reward %+.3f", cs * cs,
                        s.last ? s.last->reward.exploration : 0.0);
  }
  ImGui::End();
}

}  // namespace sar::gui
