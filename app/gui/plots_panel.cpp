#include "app/gui/plots_panel.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "app/gui/line_plot.h"
#include "app/gui/palette.h"

namespace sar::gui {
namespace {

/// Trailing mean over `window` steps, so the reward's trend reads through its noise.
std::vector<float> moving_average(const std::vector<float>& v, std::size_t window) {
  std::vector<float> out(v.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += static_cast<double>(v[i]);
    if (i >= window) sum -= static_cast<double>(v[i - window]);
    out[i] = static_cast<float>(sum / static_cast<double>(std::min(i + 1, window)));
  }
  return out;
}

}  // namespace

void draw_plots_panel(const Rect& r, const Snapshot& s) {
  if (begin_panel("Plots over steps", r, ImGuiWindowFlags_NoScrollbar)) {
    const History& h = s.history;
    if (h.size() == 0) {
      ImGui::TextDisabled("no steps yet");
    } else {
      const float avail = ImGui::GetContentRegionAvail().y - 2 * ImGui::GetStyle().ItemSpacing.y;
      const std::vector<float> avg = moving_average(h.total, 50);
      std::vector<float> victims(h.victims.size());
      const float valid = static_cast<float>(std::max(1, s.valid_pairs));
      std::transform(h.victims.begin(), h.victims.end(), victims.begin(),
                     [&](float v) { return v / valid; });
      line_plot("reward",
                {{&h.collision, palette::kCollision, "collision", true},
                 {&h.exploration, palette::kExploration, "exploration", true},
                 {&h.victim, palette::kVictim, "victim", true},
                 {&h.total, palette::rgba(240, 240, 240, 110), "total", true},
                 {&avg, palette::kTotal, "total avg 50"}},
                h.first_step, avail * 0.46f, -0.1f, 0.1f, true);
      line_plot("episode",
                {{&h.coverage, palette::kCoverage, "coverage"},
                 {&victims, palette::kVictim, "pairs found / valid pairs"}},
                h.first_step, avail * 0.31f, 0.0f, 1.0f, false);
      line_plot("tau", {{&h.tau, palette::kTau, "temperature"}}, h.first_step, avail * 0.23f, 0.0f,
                0.1f, true);
    }
  }
  ImGui::End();
}

}  // namespace sar::gui
