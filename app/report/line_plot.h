#pragma once
/// line_plot: publication figures of curves over time-steps (a median line per arm with a shaded
/// quartile band), rendered on the CPU and written as PNG. No GL, no window, deterministic bytes.

#include <optional>
#include <string>
#include <vector>

#include "app/report/axis_ticks.h"
#include "app/report/font.h"
#include "app/report/rgb.h"
#include "image/image.h"

namespace sar::report {

/// One arm: a line through (x[i], median[i]) and, when lo/hi are given, a band between them.
/// A non-finite value (NaN, inf) leaves a gap in the line and in the band.
struct Series {
  std::string label;           ///< legend text; empty = not in the legend
  std::vector<double> x;       ///< e.g. time-steps
  std::vector<double> median;  ///< the line, one value per x
  std::vector<double> lo, hi;  ///< the band (e.g. 25th and 75th percentile); both empty = none
  std::optional<Rgb> color;    ///< unset: tab10 by the series' index
};

/// Where the legend goes; `best` takes the inside corner with the least data under it, trying
/// lower right first.
enum class LegendPlace {
  best,
  lower_right,
  upper_left,
  upper_right,
  lower_left,
  outside_right,
  none
};

/// The figure: text, axis ranges (unset: fitted to the data) and pixel size.
struct PlotSpec {
  std::string title, x_label, y_label;
  std::optional<double> x_min, x_max, y_min, y_max;
  int width = 1000, height = 640;
  LegendPlace legend = LegendPlace::best;
  double line_width = 2.0;   ///< in pixels
  double band_alpha = 0.22;  ///< opacity of the quartile bands
  std::string font_path = kDefaultFontPath;
};

/// An axis-aligned rectangle in output pixels, [x0, x1) x [y0, y1).
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(Point p) const { return p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1; }
};

/// Where render_line_plot puts things: the data area, the ranges at its edges, ticks, legend.
struct PlotLayout {
  Rect axes;  ///< the data area; x_min maps to axes.x0, y_min to axes.y1
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  AxisTicks x_ticks, y_ticks;
  std::optional<Rect> legend;  ///< none when no series has a label or legend is none
  /// The pixel position of data point (x, y).
  Point to_pixel(double x, double y) const;
};

/// The layout render_line_plot uses for these inputs; throws sar::Error for malformed input.
PlotLayout line_plot_layout(const PlotSpec& spec, const std::vector<Series>& series);
/// Renders the figure as an RGB Image of spec.width x spec.height; throws sar::Error for
/// malformed input (mismatched lengths, a size out of range) and RuntimeFailure without the font.
image::Image render_line_plot(const PlotSpec& spec, const std::vector<Series>& series);
/// Renders the figure and writes it as a PNG atomically (temp + rename); throws sar::Error.
void write_line_plot_png(const std::string& path, const PlotSpec& spec,
                         const std::vector<Series>& series);

}  // namespace sar::report
