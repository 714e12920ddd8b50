#include "app/gui/scan_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "app/gui/palette.h"

namespace sar::gui {
namespace {

/// Arc of radius r (pixels) about c between bearings a0 and a1 (left positive, 0 = up).
void arc(ImDrawList* dl, ImVec2 c, float r, double a0, double a1, ImU32 col, float thickness) {
  const int n = std::max(2, static_cast<int>(std::abs(a1 - a0) * static_cast<double>(r) / 4.0));
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    dl->PathLineTo(ImVec2(c.x - r * static_cast<float>(std::sin(a)),
                          c.y - r * static_cast<float>(std::cos(a))));
  }
  dl->PathStroke(col, 0, thickness);
}

}  // namespace

void draw_scan_panel(const Rect& r, const Snapshot& s, const UiContext& ui) {
  if (begin_panel("Laser scan", r, ImGuiWindowFlags_NoScrollbar)) {
    const sensors::LaserScan& scan = s.observation.scan;
    const double range_max = scan.range_max > 0 ? scan.range_max : ui.scene.config.scan.range_max;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float text_h = 2.0f * ImGui::GetTextLineHeightWithSpacing();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const double half = 0.5 * ui.camera.horizontal_fov() + 0.05;
    const float plot_h = std::max(20.0f, avail.y - text_h);
    const float scale = static_cast<float>(
        std::min(static_cast<double>(plot_h - 14.0f) / range_max,
                 static_cast<double>(avail.x - 8.0f) / (2.0 * range_max * std::sin(half))));
    const ImVec2 c(p0.x + avail.x / 2.0f, p0.y + plot_h - 6.0f);
    ImDrawList* dl = ImGui::GetWindowDrawList();

    // Range rings every metre, the FOV edges, and the reward's proximity distance.
    for (int m = 1; m <= static_cast<int>(range_max); ++m) {
      arc(dl, c, scale * static_cast<float>(m), -half, half, palette::kGrid, 1.0f);
      char t[16];
      std::snprintf(t, sizeof t, "%d", m);
      dl->AddText(ImVec2(c.x + scale * m * static_cast<float>(std::sin(half)) + 2,
                         c.y - scale * m * static_cast<float>(std::cos(half)) - 7),
                  palette::kDim, t);
    }
    for (double a : {-half, half})
      dl->AddLine(c,
                  ImVec2(c.x - scale * static_cast<float>(range_max * std::sin(a)),
                         c.y - scale * static_cast<float>(range_max * std::cos(a))),
                  palette::kGrid);
    arc(dl, c, scale * static_cast<float>(ui.scene.config.rewards.proximity_distance), -half, half,
        palette::rgba(255, 90, 80, 110), 1.0f);

    const std::size_t n = std::min(scan.ranges.size(), scan.bearings.size());
    auto point = [&](std::size_t i, double range) {
      const double a = scan.bearings[i];
      return ImVec2(c.x - scale * static_cast<float>(range * std::sin(a)),
                    c.y - scale * static_cast<float>(range * std::cos(a)));
    };
    // Rays to the returns; +inf (nothing within range_max) faintly; -inf (nearer than range_min,
    // REP 117) as a solid stub to range_min.
    for (std::size_t i = 0; i < n; i += 10) {
      const float rr = scan.ranges[i];
      if (std::isfinite(rr))
        dl->AddLine(c, point(i, static_cast<double>(rr)), palette::kScanRay);
      else if (rr > 0)
        dl->AddLine(c, point(i, range_max), palette::rgba(255, 120, 120, 25));
      else
        dl->AddLine(c, point(i, scan.range_min), palette::kScanHit, 2.0f);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(scan.ranges[i])) continue;
      const ImVec2 p = point(i, scan.ranges[i]);
      dl->AddRectFilled(ImVec2(p.x - 1, p.y - 1), ImVec2(p.x + 1, p.y + 1), palette::kScanHit);
    }
    // Sector k spans an equal share of the beams' bearings, right (k = 0) to left.
    const std::size_t k_n = s.observation.sectors.size();
    if (n > 1 && k_n > 0) {
      const double lo = scan.bearings.front(), hi = scan.bearings.back();
      for (std::size_t k = 0; k < k_n; ++k) {
        const double a0 = lo + (hi - lo) * k / k_n, a1 = lo + (hi - lo) * (k + 1) / k_n;
        arc(dl, c, scale * static_cast<float>(s.observation.sectors[k]), a0 + 0.004, a1 - 0.004,
            palette::kSector, 3.0f);
      }
    }
    dl->AddCircleFilled(c, 4.0f, palette::kRobot);
    ImGui::Dummy(ImVec2(avail.x, plot_h));
    std::string means = "sectors R-L:";
    for (double m : s.observation.sectors) {
      char t[16];
      std::snprintf(t, sizeof t, " %.1f", m);
      means += t;
    }
    ImGui::PushStyleColor(ImGuiCol_Text, palette::kSector);
    ImGui::TextWrapped("%s", means.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::End();
}

}  // namespace sar::gui
