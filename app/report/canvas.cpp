#include "app/report/canvas.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace sar::report {
namespace {

/// The first sample index whose centre (i + 0.5) is at or after v (sample units).
int first_centre_at_or_after(double v) { return static_cast<int>(std::ceil(v - 0.5)); }

struct Crossing {
  double x;
  int winding;
};

}  // namespace

Canvas::Canvas(int width, int height, int supersample, Rgb background)
    : width_(width),
      height_(height),
      supersample_(supersample),
      samples_(static_cast<std::size_t>(width) * supersample * height * supersample * 3,
               background.r) {
  assert(width > 0 && height > 0 && supersample > 0);
  for (std::size_t i = 0; i < samples_.size(); i += 3) {
    samples_[i + 1] = background.g;
    samples_[i + 2] = background.b;
  }
  reset_clip();
}

void Canvas::set_clip(double x0, double y0, double x1, double y1) {
  const double s = supersample_;
  clip_x0_ = std::clamp(static_cast<int>(std::lround(x0 * s)), 0, width_ * supersample_);
  clip_y0_ = std::clamp(static_cast<int>(std::lround(y0 * s)), 0, height_ * supersample_);
  clip_x1_ = std::clamp(static_cast<int>(std::lround(x1 * s)), clip_x0_, width_ * supersample_);
  clip_y1_ = std::clamp(static_cast<int>(std::lround(y1 * s)), clip_y0_, height_ * supersample_);
}

void Canvas::reset_clip() {
  clip_x0_ = 0;
  clip_y0_ = 0;
  clip_x1_ = width_ * supersample_;
  clip_y1_ = height_ * supersample_;
}

void Canvas::blend_sample(int sx, int sy, Rgb color, double alpha) {
  if (sx < clip_x0_ || sx >= clip_x1_ || sy < clip_y0_ || sy >= clip_y1_ || alpha <= 0) return;
  std::uint8_t* p = &samples_[(static_cast<std::size_t>(sy) * width_ * supersample_ + sx) * 3];
  if (alpha >= 1) {
    p[0] = color.r;
    p[1] = color.g;
    p[2] = color.b;
    return;
  }
  const auto mix = [alpha](std::uint8_t dst, std::uint8_t src) {
    return static_cast<std::uint8_t>(std::lround(dst + (src - dst) * alpha));
  };
  p[0] = mix(p[0], color.r);
  p[1] = mix(p[1], color.g);
  p[2] = mix(p[2], color.b);
}

void Canvas::fill_polygon(std::span<const Point> polygon, Rgb color, double alpha) {
  if (polygon.size() < 3) return;
  const double s = supersample_;
  double min_y = polygon[0].y, max_y = polygon[0].y;
  for (const Point& p : polygon) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  const int row0 = std::max(clip_y0_, first_centre_at_or_after(min_y * s));
  const int row1 = std::min(clip_y1_, first_centre_at_or_after(max_y * s));
  std::vector<Crossing> crossings;
  for (int row = row0; row < row1; ++row) {
    const double yc = (row + 0.5) / s;
    crossings.clear();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Point& a = polygon[i];
      const Point& b = polygon[(i + 1) % polygon.size()];
      // Half-open in y so that a vertex shared by two edges is counted once.
      const bool down = a.y <= yc && yc < b.y;
      const bool up = b.y <= yc && yc < a.y;
      if (!down && !up) continue;
      const double x = a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y);
      crossings.push_back({x * s, down ? 1 : -1});
    }
    std::sort(crossings.begin(), crossings.end(),
              [](const Crossing& l, const Crossing& r) { return l.x < r.x; });
    int winding = 0;
    for (std::size_t i = 0; i + 1 < crossings.size(); ++i) {
      winding += crossings[i].winding;
      if (winding == 0) continue;
      const int c0 = std::max(clip_x0_, first_centre_at_or_after(crossings[i].x));
      const int c1 = std::min(clip_x1_, first_centre_at_or_after(crossings[i + 1].x));
      for (int col = c0; col < c1; ++col) blend_sample(col, row, color, alpha);
    }
  }
}

void Canvas::fill_rect(double x0, double y0, double x1, double y1, Rgb color, double alpha) {
  const Point corners[] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  fill_polygon(corners, color, alpha);
}

void Canvas::fill_disc(Point centre, double radius, Rgb color) {
  // Enough vertices that the polygon's error stays under a quarter of a sample.
  const double r_samples = radius * supersample_;
  const int n = std::clamp(static_cast<int>(std::ceil(
                               std::numbers::pi / std::acos(1 - 0.25 / std::max(r_samples, 0.5)))),
                           8, 64);
  std::vector<Point> disc(n);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    disc[i] = {centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)};
  }
  fill_polygon(disc, color);
}

void Canvas::stroke_polyline(std::span<const Point> points, double width, Rgb color) {
  const double r = width / 2;
  for (std::size_t i = 0; i < points.size(); ++i) {
    fill_disc(points[i], r, color);
    if (i + 1 == points.size()) break;
    const Point a = points[i], b = points[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len = std::hypot(dx, dy);
    if (len == 0) continue;
    const double nx = -dy / len * r, ny = dx / len * r;
    const Point quad[] = {
        {a.x + nx, a.y + ny}, {b.x + nx, b.y + ny}, {b.x - nx, b.y - ny}, {a.x - nx, a.y - ny}};
    fill_polygon(quad, color);
  }
}

image::Image Canvas::resolve() const {
  image::Image image{width_, height_, 3, {}};
  image.pixels.resize(static_cast<std::size_t>(width_) * height_ * 3);
  const int s = supersample_;
  const std::size_t row_stride = static_cast<std::size_t>(width_) * s * 3;
  const int n = s * s;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      int sum[3] = {0, 0, 0};
      for (int j = 0; j < s; ++j) {
        const std::uint8_t* row = &samples_[(static_cast<std::size_t>(y) * s + j) * row_stride];
        for (int i = 0; i < s; ++i)
          for (int c = 0; c < 3; ++c) sum[c] += row[(static_cast<std::size_t>(x) * s + i) * 3 + c];
      }
      for (int c = 0; c < 3; ++c)
        image.pixels[(static_cast<std::size_t>(y) * width_ + x) * 3 + c] =
            static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return image;
}

}  // namespace sar::report
