#include "app/gui/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/gui/palette.h"

namespace sar::gui {

void line_plot(const char* title, const std::vector<PlotSeries>& series, long first_step,
               float height, float lo, float hi, bool fit) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float width = ImGui::GetContentRegionAvail().x;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float line = ImGui::GetTextLineHeight();
  const std::size_t n = series.empty() ? 0 : series.front().values->size();
  if (fit)
    for (const PlotSeries& s : series)
      for (float v : *s.values)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (hi - lo < 1e-6f) hi = lo + 1.0f;

  const float axis_w = 40.0f;
  const ImVec2 a(p0.x + axis_w, p0.y + line + 2), b(p0.x + width - 2, p0.y + height - line - 2);
  dl->AddRectFilled(a, b, palette::rgba(24, 25, 30));
  dl->AddRect(a, b, palette::kGrid);
  auto y_of = [&](float v) { return b.y - (b.y - a.y) * (std::clamp(v, lo, hi) - lo) / (hi - lo); };
  if (lo < 0 && hi > 0) dl->AddLine(ImVec2(a.x, y_of(0)), ImVec2(b.x, y_of(0)), palette::kGrid);

  // Title and legend on the top line.
  dl->AddText(p0, palette::kText, title);
  float lx = p0.x + ImGui::CalcTextSize(title).x + 12;
  for (const PlotSeries& s : series) {
    dl->AddRectFilled(ImVec2(lx, p0.y + 4), ImVec2(lx + 10, p0.y + line - 3), s.color);
    dl->AddText(ImVec2(lx + 13, p0.y), palette::kDim, s.label);
    lx += 13 + ImGui::CalcTextSize(s.label).x + 10;
  }
  char t[32];
  std::snprintf(t, sizeof t, "%.2f", static_cast<double>(hi));
  dl->AddText(ImVec2(a.x - 4 - ImGui::CalcTextSize(t).x, a.y - 2), palette::kDim, t);
  std::snprintf(t, sizeof t, "%.2f", static_cast<double>(lo));
  dl->AddText(ImVec2(a.x - 4 - ImGui::CalcTextSize(t).x, b.y - line + 2), palette::kDim, t);
  if (n > 0) {
    std::snprintf(t, sizeof t, "step %ld", first_step);
    dl->AddText(ImVec2(a.x, b.y + 1), palette::kDim, t);
    std::snprintf(t, sizeof t, "%ld", first_step + static_cast<long>(n) - 1);
    dl->AddText(ImVec2(b.x - ImGui::CalcTextSize(t).x, b.y + 1), palette::kDim, t);
  }

  if (n >= 1) {
    dl->PushClipRect(a, b, true);
    const float plot_w = b.x - a.x;
    const int columns = std::max(1, static_cast<int>(plot_w));
    std::vector<ImVec2> pts;
    // Non-finite values (a step without that quantity) leave a gap: the line is drawn in runs.
    auto flush = [&](ImU32 color) {
      if (pts.size() == 1)
        dl->AddCircleFilled(pts[0], 1.5f, color);
      else if (pts.size() > 1)
        dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), color, 0, 1.0f);
      pts.clear();
    };
    for (const PlotSeries& s : series) {
      const std::vector<float>& v = *s.values;
      if (static_cast<int>(n) <= columns) {
        for (std::size_t i = 0; i < n; ++i) {
          if (!std::isfinite(v[i])) {
            flush(s.color);
            continue;
          }
          const float x =
              n == 1 ? a.x : a.x + plot_w * static_cast<float>(i) / static_cast<float>(n - 1);
          pts.emplace_back(x, y_of(v[i]));
        }
      } else {
        // Many steps per pixel column: one point per column, its mean or its extreme.
        for (int c = 0; c < columns; ++c) {
          const std::size_t i0 =
              n * static_cast<std::size_t>(c) / static_cast<std::size_t>(columns);
          const std::size_t i1 = std::max(
              i0 + 1, n * static_cast<std::size_t>(c + 1) / static_cast<std::size_t>(columns));
          float acc = 0.0f, ext = 0.0f;
          int finite = 0;
          for (std::size_t i = i0; i < i1; ++i) {
            if (!std::isfinite(v[i])) continue;
            acc += v[i];
            ++finite;
            if (std::abs(v[i]) > std::abs(ext)) ext = v[i];
          }
          if (finite == 0) {
            flush(s.color);
            continue;
          }
          pts.emplace_back(a.x + static_cast<float>(c),
                           y_of(s.extremes ? ext : acc / static_cast<float>(finite)));
        }
      }
      flush(s.color);
    }
    dl->PopClipRect();
  }
  ImGui::Dummy(ImVec2(width, height));
}

}  // namespace sar::gui
