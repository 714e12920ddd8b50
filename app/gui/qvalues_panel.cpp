#include "app/gui/qvalues_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "app/gui/palette.h"

namespace sar::gui {
namespace {

constexpr const char* kNetworkLabels[sim::kMotions + 1] = {"F",   "R60", "R30", "R15",
                                                           "L15", "L30", "L60", "vict"};
constexpr const char* kTableLabels[3] = {"L90", "F", "R90"};

/// "0.35" -> ".35", "-0.26" -> "-.26": narrow enough for a bar's width.
void compact(char* t) {
  char* z = t[0] == '-' ? t + 1 : t;
  if (z[0] == '0' && z[1] == '.')
    for (char* p = z; *p != '\0'; ++p) p[0] = p[1];
}

/// The vertical scale of a chart: value to screen y.
struct ChartY {
  float top, bottom;
  double lo, hi;
  float at(double x) const {
    return top + (bottom - top) * static_cast<float>((hi - std::clamp(x, lo, hi)) / (hi - lo));
  }
};

/// A column chart: one bar per value between lo and hi (0 drawn as the baseline), labels under
/// the chart, each value's text just beyond its bar's end (a text line is kept free above and,
/// when values go negative, below the bars, so the text always fits).
ChartY bars(ImDrawList* dl, ImVec2 p0, ImVec2 size, const double* v, int n, int slots, double lo,
            double hi, int chosen, const char* const* labels, const char* fmt, ImU32 color) {
  const float th = ImGui::GetTextLineHeight();
  const float chart_h = size.y - th - 2;
  const float top = p0.y + th + 1, bottom = p0.y + chart_h - (lo < 0 ? th + 1 : 0);
  const float slot = size.x / static_cast<float>(slots);
  const ChartY scale{top, bottom, lo, hi};
  auto y_of = [&](double x) { return scale.at(x); };
  const float base = y_of(std::clamp(0.0, lo, hi));
  dl->AddLine(ImVec2(p0.x, base), ImVec2(p0.x + size.x, base), palette::kGrid);
  for (int i = 0; i < n; ++i) {
    const float x0 = p0.x + slot * static_cast<float>(i) + 3,
                x1 = p0.x + slot * static_cast<float>(i + 1) - 3;
    const bool finite = std::isfinite(v[i]);
    const float y = finite ? y_of(v[i]) : base;
    const ImU32 c = i == chosen ? palette::kChosen : color;
    dl->AddRectFilled(ImVec2(x0, std::min(y, base)),
                      ImVec2(x1, std::max(y, base) + (y == base ? 1 : 0)), c);
    if (i == chosen)
      dl->AddRect(ImVec2(x0 - 2, p0.y), ImVec2(x1 + 2, p0.y + chart_h), palette::kChosen);
    char t[16];
    if (finite)
      std::snprintf(t, sizeof t, fmt, v[i]);
    else
      std::snprintf(t, sizeof t, "-");
    compact(t);
    const ImVec2 ts = ImGui::CalcTextSize(t);
    const float ty = (finite && v[i] < 0) ? y + 1 : y - ts.y - 1;
    dl->AddText(ImVec2(0.5f * (x0 + x1 - ts.x), ty), palette::kText, t);
    const ImVec2 ls = ImGui::CalcTextSize(labels[i]);
    dl->AddText(ImVec2(0.5f * (x0 + x1 - ls.x), p0.y + chart_h + 2),
                i == chosen ? palette::kChosen : palette::kDim, labels[i]);
  }
  return scale;
}

const char* kind_name(agents::SearcherPolicy::Candidate::Kind kind) {
  using Kind = agents::SearcherPolicy::Candidate::Kind;
  switch (kind) {
    case Kind::Frontier:
      return "frontier";
    case Kind::FeatureView:
      return "feature view";
    case Kind::Stop:
      return "stop";
    case Kind::Explore:
      return "explore";
  }
  return "?";
}

/// The searcher's candidate goals, one line each (kind and Q-value), the chosen one highlighted:
/// the cost map shows where they are.
void draw_goal_values(const Snapshot& s) {
  if (s.candidates.empty()) {
    ImGui::TextDisabled("searcher: no candidate goals yet");
    return;
  }
  ImGui::TextDisabled("searcher goals (on the cost map)");
  const float bottom = ImGui::GetCursorScreenPos().y + ImGui::GetContentRegionAvail().y;
  for (std::size_t i = 0; i < s.candidates.size(); ++i) {
    if (ImGui::GetCursorScreenPos().y + ImGui::GetTextLineHeight() > bottom) {
      ImGui::TextDisabled("... %zu more", s.candidates.size() - i);
      break;
    }
    const GoalCandidate& g = s.candidates[i];
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(g.chosen ? palette::kChosen : palette::kText),
                       "%s %-12s Q %+.3f", g.chosen ? ">" : " ", kind_name(g.kind), g.value);
  }
}

}  // namespace

void draw_qvalues_panel(const Rect& r, const Snapshot& s) {
  const Decision& d = s.decision;
  const agents::Choice& c = d.choice;
  if (begin_panel("Q-values (last decision)", r, ImGuiWindowFlags_NoScrollbar)) {
    if (s.mode == Mode::Search) {
      draw_goal_values(s);
    } else if (c.values.empty()) {
      // Only the learners compute values; the others choose another way.
      ImGui::TextDisabled(s.mode == Mode::Frontier
                              ? "the frontier planner chooses by path cost: no values"
                          : s.mode == Mode::Teleop ? "teleop: you choose, nothing is computed"
                                                   : "no decision yet");
    } else {
      const std::vector<double>& q = c.values;
      const int chosen = c.output;
      const ImVec2 avail = ImGui::GetContentRegionAvail();
      const float line = ImGui::GetTextLineHeightWithSpacing();
      ImDrawList* dl = ImGui::GetWindowDrawList();
      const int motions = static_cast<int>(c.probabilities.size());
      const int slots = d.tabular ? 3 : sim::kMotions + 1;
      const char* const* labels = d.tabular ? kTableLabels : kNetworkLabels;
      if (chosen >= 0)
        ImGui::Text("step %ld: %s chose %s", d.step, mode_info(s.mode).id, labels[chosen]);
      else
        ImGui::TextDisabled("current state, nothing chosen yet");
      const float chart_h = std::max(40.0f, (avail.y - 3.0f * line) * 0.55f);
      ImVec2 p0 = ImGui::GetCursorScreenPos();
      double lo = 0.0, hi = 0.0;
      for (int i = 0; i < motions; ++i)
        if (std::isfinite(q[static_cast<std::size_t>(i)])) {
          lo = std::min(lo, q[static_cast<std::size_t>(i)]);
          hi = std::max(hi, q[static_cast<std::size_t>(i)]);
        }
      const double pad = 0.15 * std::max(1e-6, hi - lo);
      lo -= lo < 0 ? pad : 0;
      hi += pad;
      const float motion_w = avail.x * motions / slots;
      bars(dl, p0, ImVec2(motion_w, chart_h), q.data(), motions, motions, lo, hi, chosen, labels,
           "%.2f", palette::kBar);
      if (!d.tabular && q.size() > static_cast<std::size_t>(sim::kMotions)) {
        // The victim output on its own 0-1 axis, with the 0.5 "victim here" threshold.
        const ImVec2 vp(p0.x + motion_w, p0.y);
        const ImVec2 vs(avail.x - motion_w, chart_h);
        const double v = q[sim::kMotions];
        const ChartY y = bars(dl, vp, vs, &v, 1, 1, std::min(0.0, 1.15 * v), std::max(1.0, v), -1,
                              labels + sim::kMotions, "%.2f",
                              v > 0.5 ? palette::kValidPair : palette::rgba(140, 140, 140));
        const float ty = y.at(0.5);
        dl->AddLine(ImVec2(vp.x, ty), ImVec2(vp.x + vs.x, ty), palette::rgba(255, 255, 255), 1.5f);
        const ImVec2 ls = ImGui::CalcTextSize("0.5");
        const ImVec2 lp(vp.x + 0.5f * (vs.x - ls.x), ty - ls.y - 1);
        dl->AddRectFilled(lp, ImVec2(lp.x + ls.x, lp.y + ls.y), palette::rgba(0, 0, 0, 190));
        dl->AddText(lp, palette::rgba(255, 255, 255), "0.5");
      }
      ImGui::Dummy(ImVec2(avail.x, chart_h));
      ImGui::Text("Boltzmann p(a) at tau %.3f", c.tau);
      p0 = ImGui::GetCursorScreenPos();
      const float prob_h = std::max(30.0f, ImGui::GetContentRegionAvail().y - 2);
      bars(dl, p0, ImVec2(motion_w, prob_h), c.probabilities.data(), motions, motions, 0.0, 1.0,
           chosen, labels, "%.2f", palette::rgba(120, 190, 140));
      ImGui::Dummy(ImVec2(avail.x, prob_h));
    }
  }
  ImGui::End();
}

}  // namespace sar::gui
