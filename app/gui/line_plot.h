#pragma once
/// line_plot: several series over steps in one frame, with a legend and the y range labelled
/// (ImGui's PlotLines draws one series; Debian ships no implot).

#include <vector>

#include <imgui.h>

namespace sar::gui {

/// One series to plot.
struct PlotSeries {
  const std::vector<float>* values;
  ImU32 color;
  const char* label;
  bool extremes =
      false;  ///< when squeezing many steps into a pixel, keep the largest |value| (spikes)
};

/// Draws the series (all the same length, oldest first) in a width x height frame at the cursor;
/// y spans [lo, hi] (grown to the data when fit is true). first_step labels the x axis.
void line_plot(const char* title, const std::vector<PlotSeries>& series, long first_step,
               float height, float lo, float hi, bool fit);

}  // namespace sar::gui
