#include "app/report/line_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

#include "app/report/canvas.h"
#include "engine/core/error.h"
#include "image/png_io.h"

namespace sar::report {
namespace {

// matplotlib's defaults at 100 dpi, roughly: 10 pt text, black spines, light grid.
constexpr int kSupersample = 3;
constexpr double kTitlePx = 16, kLabelPx = 14, kTickPx = 13, kLegendPx = 13;
constexpr double kTickLength = 4, kMargin = 12;
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kText{20, 20, 20};
constexpr Rgb kSpine{38, 38, 38};
constexpr Rgb kGrid{225, 225, 225};
constexpr Rgb kLegendEdge{204, 204, 204};
constexpr double kLegendPad = 8, kLegendRow = 20, kSwatchWidth = 28, kSwatchGap = 8;

bool finite(double v) { return std::isfinite(v); }

std::string quoted(const Series& s) { return "series '" + s.label + "'"; }

void validate(const PlotSpec& spec, const std::vector<Series>& series) {
  if (spec.width < 200 || spec.width > 8000 || spec.height < 150 || spec.height > 8000)
    throw LogicError("line plot: size " + std::to_string(spec.width) + "x" +
                     std::to_string(spec.height) + " is outside 200..8000 x 150..8000 pixels");
  for (const auto& [lo, hi, axis] :
       {std::tuple{spec.x_min, spec.x_max, "x"}, std::tuple{spec.y_min, spec.y_max, "y"}}) {
    if ((lo && !finite(*lo)) || (hi && !finite(*hi)))
      throw LogicError(std::string("line plot: the ") + axis + " range must be finite");
    if (lo && hi && *lo >= *hi)
      throw LogicError(std::string("line plot: ") + axis + "_min must be below " + axis + "_max");
  }
  if (!(spec.line_width > 0) || !(spec.band_alpha >= 0 && spec.band_alpha <= 1))
    throw LogicError("line plot: line_width must be > 0 and band_alpha in [0, 1]");
  for (const Series& s : series) {
    if (s.median.size() != s.x.size())
      throw LogicError("line plot: " + quoted(s) + ": " + std::to_string(s.x.size()) +
                       " x values but " + std::to_string(s.median.size()) + " medians");
    if (s.lo.size() != s.hi.size() || (!s.lo.empty() && s.lo.size() != s.x.size()))
      throw LogicError("line plot: " + quoted(s) +
                       ": the band needs lo and hi with one value per x (" +
                       std::to_string(s.x.size()) + "), got " + std::to_string(s.lo.size()) +
                       " and " + std::to_string(s.hi.size()));
  }
}

bool has_band(const Series& s) { return !s.lo.empty(); }

/// The extent of the data along one axis.
struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!finite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

/// The axis range: given limits win; unset ones follow the data, padded by `pad` of the span.
std::pair<double, double> axis_range(const Extent& data, std::optional<double> min,
                                     std::optional<double> max, double pad) {
  double lo = min ? *min : data.empty() ? 0.0 : data.lo;
  double hi = max ? *max : data.empty() ? 1.0 : data.hi;
  if (!min && !max && lo == hi) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double span = hi - lo;
  if (!min) lo -= pad * span;
  if (!max) hi += pad * span;
  if (!(lo < hi)) {  // one limit given on the wrong side of all the data
    if (min)
      hi = lo + 1;
    else
      lo = hi - 1;
  }
  return {lo, hi};
}

Rgb color_of(const std::vector<Series>& series, std::size_t i) {
  return series[i].color ? *series[i].color : tab10(i);
}

/// Index runs [begin, end) where ok(i) holds, i.e. the pieces between gaps.
template <typename Ok>
std::vector<std::pair<std::size_t, std::size_t>> runs(std::size_t n, Ok ok) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < n;) {
    if (!ok(i)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && ok(j)) ++j;
    out.emplace_back(i, j);
    i = j;
  }
  return out;
}

bool line_ok(const Series& s, std::size_t i) { return finite(s.x[i]) && finite(s.median[i]); }
bool band_ok(const Series& s, std::size_t i) {
  return finite(s.x[i]) && finite(s.lo[i]) && finite(s.hi[i]);
}

struct LegendSize {
  double width = 0, height = 0;
  int entries = 0;
};

LegendSize legend_size(const std::vector<Series>& series, const Font& font) {
  LegendSize size;
  double text = 0;
  for (const Series& s : series) {
    if (s.label.empty()) continue;
    ++size.entries;
    text = std::max(text, font.text_width(s.label, kLegendPx));
  }
  size.width = std::ceil(2 * kLegendPad + kSwatchWidth + kSwatchGap + text);
  size.height = std::ceil(kLegendPad + size.entries * kLegendRow);
  return size;
}

/// How much of the data a legend at rect would hide: line samples count 4, band samples 1.
double data_under(const PlotLayout& layout, const std::vector<Series>& series, const Rect& rect) {
  double score = 0;
  const auto along = [&](Point a, Point b, double weight) {
    const int n = std::max(1, static_cast<int>(std::hypot(b.x - a.x, b.y - a.y) / 2));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      if (rect.contains({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t})) score += weight;
    }
  };
  for (const Series& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (has_band(s) && band_ok(s, i))
        along(layout.to_pixel(s.x[i], s.lo[i]), layout.to_pixel(s.x[i], s.hi[i]), 1);
      if (i + 1 < s.x.size() && line_ok(s, i) && line_ok(s, i + 1))
        along(layout.to_pixel(s.x[i], s.median[i]), layout.to_pixel(s.x[i + 1], s.median[i + 1]),
              4);
    }
  }
  return score;
}

PlotLayout compute_layout(const PlotSpec& spec, const std::vector<Series>& series,
                          const Font& font) {
  PlotLayout layout;

  Extent xs, ys;
  for (const Series& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!finite(s.x[i])) continue;
      const bool line = finite(s.median[i]);
      const bool band = has_band(s) && band_ok(s, i);
      if (line) ys.add(s.median[i]);
      if (band) {
        ys.add(s.lo[i]);
        ys.add(s.hi[i]);
      }
      if (line || band) xs.add(s.x[i]);
    }
  }
  std::tie(layout.x_min, layout.x_max) = axis_range(xs, spec.x_min, spec.x_max, 0.0);
  std::tie(layout.y_min, layout.y_max) = axis_range(ys, spec.y_min, spec.y_max, 0.05);

  const LegendSize legend = legend_size(series, font);
  const bool show_legend = legend.entries > 0 && spec.legend != LegendPlace::none;
  const bool outside = show_legend && spec.legend == LegendPlace::outside_right;

  // Vertical margins first: the y ticks depend on the axes' height, the left margin on them.
  const double top =
      kMargin + (spec.title.empty() ? 0 : font.cap_height(kTitlePx) + font.descent(kTitlePx) + 12);
  const double bottom =
      1 + kTickLength + 5 + font.cap_height(kTickPx) + font.descent(kTickPx) +
      (spec.x_label.empty() ? 0 : 6 + font.cap_height(kLabelPx) + font.descent(kLabelPx)) + kMargin;
  layout.axes.y0 = std::round(top);
  layout.axes.y1 = std::round(spec.height - bottom);
  const double axes_h = layout.axes.y1 - layout.axes.y0;
  layout.y_ticks = nice_ticks(layout.y_min, layout.y_max, static_cast<int>(axes_h / 60) + 1);

  double label_w = 0;
  for (const std::string& l : layout.y_ticks.labels)
    label_w = std::max(label_w, font.text_width(l, kTickPx));
  const double left =
      kMargin +
      (spec.y_label.empty() ? 0 : font.cap_height(kLabelPx) + font.descent(kLabelPx) + 10) +
      label_w + 5 + kTickLength + 1;
  const double right = 24 + (outside ? legend.width + 16 : 0);
  layout.axes.x0 = std::round(left);
  layout.axes.x1 = std::round(spec.width - right);
  const double axes_w = layout.axes.x1 - layout.axes.x0;

  // As many x ticks as fit with their labels well apart.
  for (int max_ticks = std::max(2, static_cast<int>(axes_w / 100) + 1);; --max_ticks) {
    layout.x_ticks = nice_ticks(layout.x_min, layout.x_max, max_ticks);
    double widest = 0;
    for (const std::string& l : layout.x_ticks.labels)
      widest = std::max(widest, font.text_width(l, kTickPx));
    const double spacing = axes_w * layout.x_ticks.step / (layout.x_max - layout.x_min);
    if (spacing >= widest + 16 || max_ticks <= 2) break;
  }

  if (!show_legend) return layout;
  const Rect& a = layout.axes;
  const double inset = 10;
  if (outside) {
    layout.legend = Rect{a.x1 + 16, a.y0, a.x1 + 16 + legend.width, a.y0 + legend.height};
    return layout;
  }
  const auto corner = [&](LegendPlace place) {
    const bool right_side = place == LegendPlace::lower_right || place == LegendPlace::upper_right;
    const bool lower = place == LegendPlace::lower_right || place == LegendPlace::lower_left;
    const double x0 = right_side ? a.x1 - inset - legend.width : a.x0 + inset;
    const double y0 = lower ? a.y1 - inset - legend.height : a.y0 + inset;
    return Rect{x0, y0, x0 + legend.width, y0 + legend.height};
  };
  if (spec.legend != LegendPlace::best) {
    layout.legend = corner(spec.legend);
    return layout;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const LegendPlace place : {LegendPlace::lower_right, LegendPlace::upper_left,
                                  LegendPlace::upper_right, LegendPlace::lower_left}) {
    const Rect r = corner(place);
    const double score = data_under(layout, series, r);
    if (score < best) {
      best = score;
      layout.legend = r;
    }
  }
  return layout;
}

/// Draws text aligned horizontally at x (0 left, 0.5 centre, 1 right) on the given baseline.
void draw_text(Canvas& canvas, const Font& font, const std::string& text, double x, double baseline,
               double px, double align) {
  font.draw(canvas, text, {x - align * font.text_width(text, px), baseline}, px, kText);
}

void draw_outline(Canvas& canvas, const Rect& r, Rgb color) {
  canvas.fill_rect(r.x0 - 1, r.y0 - 1, r.x1 + 1, r.y0, color);
  canvas.fill_rect(r.x0 - 1, r.y1, r.x1 + 1, r.y1 + 1, color);
  canvas.fill_rect(r.x0 - 1, r.y0, r.x0, r.y1, color);
  canvas.fill_rect(r.x1, r.y0, r.x1 + 1, r.y1, color);
}

void draw_data(Canvas& canvas, const PlotLayout& layout, const PlotSpec& spec,
               const std::vector<Series>& series) {
  const Rect& a = layout.axes;
  canvas.set_clip(a.x0, a.y0, a.x1, a.y1);
  // Every band first, so that no band veils another arm's median line.
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    if (!has_band(s)) continue;
    for (const auto& [begin, end] :
         runs(s.x.size(), [&](std::size_t i) { return band_ok(s, i); })) {
      std::vector<Point> polygon;
      for (std::size_t i = begin; i < end; ++i) polygon.push_back(layout.to_pixel(s.x[i], s.hi[i]));
      for (std::size_t i = end; i-- > begin;) polygon.push_back(layout.to_pixel(s.x[i], s.lo[i]));
      canvas.fill_polygon(polygon, color_of(series, k), spec.band_alpha);
    }
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    for (const auto& [begin, end] :
         runs(s.x.size(), [&](std::size_t i) { return line_ok(s, i); })) {
      std::vector<Point> line;
      for (std::size_t i = begin; i < end; ++i)
        line.push_back(layout.to_pixel(s.x[i], s.median[i]));
      canvas.stroke_polyline(line, spec.line_width, color_of(series, k));
    }
  }
  canvas.reset_clip();
}

void draw_axes(Canvas& canvas, const PlotLayout& layout, const PlotSpec& spec, const Font& font) {
  const Rect& a = layout.axes;
  const double tick_cap = font.cap_height(kTickPx);
  for (const double v : layout.x_ticks.values) {
    const double col = std::floor(layout.to_pixel(v, layout.y_min).x);
    canvas.fill_rect(col, a.y0, col + 1, a.y1, kGrid);
  }
  for (const double v : layout.y_ticks.values) {
    const double row = std::floor(layout.to_pixel(layout.x_min, v).y);
    canvas.fill_rect(a.x0, row, a.x1, row + 1, kGrid);
  }
  draw_outline(canvas, a, kSpine);

  const double x_baseline = a.y1 + 1 + kTickLength + 5 + tick_cap;
  for (std::size_t i = 0; i < layout.x_ticks.values.size(); ++i) {
    const double col = std::floor(layout.to_pixel(layout.x_ticks.values[i], layout.y_min).x);
    canvas.fill_rect(col, a.y1 + 1, col + 1, a.y1 + 1 + kTickLength, kSpine);
    draw_text(canvas, font, layout.x_ticks.labels[i], col + 0.5, x_baseline, kTickPx, 0.5);
  }
  for (std::size_t i = 0; i < layout.y_ticks.values.size(); ++i) {
    const double row = std::floor(layout.to_pixel(layout.x_min, layout.y_ticks.values[i]).y);
    canvas.fill_rect(a.x0 - 1 - kTickLength, row, a.x0 - 1, row + 1, kSpine);
    draw_text(canvas, font, layout.y_ticks.labels[i], a.x0 - 1 - kTickLength - 5,
              row + 0.5 + tick_cap / 2, kTickPx, 1.0);
  }

  const double mid_x = (a.x0 + a.x1) / 2, mid_y = (a.y0 + a.y1) / 2;
  if (!spec.x_label.empty())
    draw_text(canvas, font, spec.x_label, mid_x,
              x_baseline + font.descent(kTickPx) + 6 + font.cap_height(kLabelPx), kLabelPx, 0.5);
  if (!spec.y_label.empty())
    font.draw(
        canvas, spec.y_label,
        {kMargin + font.cap_height(kLabelPx), mid_y + font.text_width(spec.y_label, kLabelPx) / 2},
        kLabelPx, kText, /*vertical=*/true);
  if (!spec.title.empty())
    draw_text(canvas, font, spec.title, mid_x, kMargin + font.cap_height(kTitlePx), kTitlePx, 0.5);
}

void draw_legend(Canvas& canvas, const PlotLayout& layout, const PlotSpec& spec,
                 const std::vector<Series>& series, const Font& font) {
  if (!layout.legend) return;
  const Rect& r = *layout.legend;
  canvas.fill_rect(r.x0, r.y0, r.x1, r.y1, kWhite, 0.85);
  draw_outline(canvas, r, kLegendEdge);
  double row_top = r.y0 + kLegendPad / 2;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    if (s.label.empty()) continue;
    const double cy = std::round(row_top + kLegendRow / 2);
    const double x0 = r.x0 + kLegendPad, x1 = x0 + kSwatchWidth;
    const Rgb color = color_of(series, k);
    if (has_band(s)) canvas.fill_rect(x0, cy - 6, x1, cy + 6, color, spec.band_alpha);
    const Point line[] = {{x0 + spec.line_width / 2, cy}, {x1 - spec.line_width / 2, cy}};
    canvas.stroke_polyline(line, spec.line_width, color);
    draw_text(canvas, font, s.label, x1 + kSwatchGap, cy + font.cap_height(kLegendPx) / 2,
              kLegendPx, 0.0);
    row_top += kLegendRow;
  }
}

}  // namespace

Point PlotLayout::to_pixel(double x, double y) const {
  return {axes.x0 + (x - x_min) / (x_max - x_min) * (axes.x1 - axes.x0),
          axes.y1 - (y - y_min) / (y_max - y_min) * (axes.y1 - axes.y0)};
}

PlotLayout line_plot_layout(const PlotSpec& spec, const std::vector<Series>& series) {
  validate(spec, series);
  return compute_layout(spec, series, Font(spec.font_path));
}

image::Image render_line_plot(const PlotSpec& spec, const std::vector<Series>& series) {
  validate(spec, series);
  const Font font(spec.font_path);
  const PlotLayout layout = compute_layout(spec, series, font);
  Canvas canvas(spec.width, spec.height, kSupersample, kWhite);
  draw_axes(canvas, layout, spec, font);
  draw_data(canvas, layout, spec, series);
  draw_legend(canvas, layout, spec, series, font);
  return canvas.resolve();
}

void write_line_plot_png(const std::string& path, const PlotSpec& spec,
                         const std::vector<Series>& series) {
  image::write_png(path, render_line_plot(spec, series));
}

}  // namespace sar::report
