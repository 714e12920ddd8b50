#include "app/report/costmap_image.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sar::report {
namespace {

struct Canvas {
  image::Image& img;
  void put(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    std::uint8_t* p = &img.pixels[(static_cast<std::size_t>(y) * img.width + x) * 3];
    p[0] = r;
    p[1] = g;
    p[2] = b;
  }
  void disc(double cx, double cy, double radius, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const int x0 = static_cast<int>(std::floor(cx - radius)),
              x1 = static_cast<int>(std::ceil(cx + radius));
    const int y0 = static_cast<int>(std::floor(cy - radius)),
              y1 = static_cast<int>(std::ceil(cy + radius));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= radius) put(x, y, r, g, b);
  }
  void line(double ax, double ay, double bx, double by, double width, std::uint8_t r,
            std::uint8_t g, std::uint8_t b) {
    const double len = std::hypot(bx - ax, by - ay);
    const int n = std::max(1, static_cast<int>(std::ceil(len * 2.0)));
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      disc(ax + t * (bx - ax), ay + t * (by - ay), width / 2.0, r, g, b);
    }
  }
};

}  // namespace

image::Image costmap_image(const mapping::Costmap& map, const std::vector<Pose2>& trail,
                           int scale) {
  scale = std::max(1, scale);
  const int w = map.width(), h = map.height();
  image::Image img{w * scale, h * scale, 3,
                   std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * scale * scale * 3)};
  Canvas c{img};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t v = map.at(x, y);
      const std::uint8_t grey = v == mapping::Costmap::kFree     ? 255
                                : v == mapping::Costmap::kLethal ? 0
                                                                 : 160;
      const int row = h - 1 - y;  // north up: the map's row 0 is the south edge
      for (int dy = 0; dy < scale; ++dy)
        for (int dx = 0; dx < scale; ++dx)
          c.put(x * scale + dx, row * scale + dy, grey, grey, grey);
    }
  // World point -> image pixel (continuous).
  const Eigen::Vector2d origin = map.bounds().min();
  const double px_per_m = scale / map.resolution();
  auto to_px = [&](const Pose2& p) {
    return std::pair<double, double>{(p.x - origin.x()) * px_per_m,
                                     h * scale - (p.y - origin.y()) * px_per_m};
  };
  for (std::size_t i = 1; i < trail.size(); ++i) {
    const auto [ax, ay] = to_px(trail[i - 1]);
    const auto [bx, by] = to_px(trail[i]);
    c.line(ax, ay, bx, by, std::max(1.5, 0.6 * scale), 31, 119, 180);
  }
  if (!trail.empty()) {
    const auto [sx, sy] = to_px(trail.front());
    c.disc(sx, sy, 2.5 * scale, 44, 160, 44);
    const auto [ex, ey] = to_px(trail.back());
    c.disc(ex, ey, 2.5 * scale, 214, 39, 40);
  }
  return img;
}

}  // namespace sar::report
