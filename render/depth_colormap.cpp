#include "render/depth_colormap.h"

#include <algorithm>
#include <cmath>

namespace sar::render {

void turbo(double t, std::uint8_t rgb[3]) {
  // Polynomial fit of Turbo (Mikhailov 2019, Apache-2.0 reference approximation).
  t = std::clamp(t, 0.0, 1.0);
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
  const double r = 0.13572138 + 4.61539260 * t - 42.66032258 * t2 + 132.13108234 * t3 -
                   152.94239396 * t4 + 59.28637943 * t5;
  const double g = 0.09140261 + 2.19418839 * t + 4.84296658 * t2 - 14.18503333 * t3 +
                   4.27729857 * t4 + 2.82956604 * t5;
  const double b = 0.10667330 + 12.64194608 * t - 60.58204836 * t2 + 110.36276771 * t3 -
                   89.90310912 * t4 + 27.34824973 * t5;
  const double c[3] = {r, g, b};
  for (int i = 0; i < 3; ++i)
    rgb[i] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(c[i], 0.0, 1.0)));
}

image::Image colorize_depth(const std::vector<float>& depth, int width, int height, double near,
                            double far) {
  image::Image img;
  colorize_depth(depth, width, height, near, far, img);
  return img;
}

void colorize_depth(const std::vector<float>& depth, int width, int height, double near, double far,
                    image::Image& out) {
  out.width = width;
  out.height = height;
  out.channels = 3;
  out.pixels.assign(depth.size() * 3, 0);
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (!std::isfinite(depth[i])) continue;  // invalid or too near stays black
    turbo((static_cast<double>(depth[i]) - near) / (far - near), &out.pixels[3 * i]);
  }
}

std::vector<std::uint16_t> depth_to_millimetres(const std::vector<float>& depth) {
  std::vector<std::uint16_t> mm(depth.size(), 0);
  for (std::size_t i = 0; i < depth.size(); ++i)
    if (std::isfinite(depth[i]) && depth[i] > 0.0f)
      mm[i] = static_cast<std::uint16_t>(
          std::min(65535L, std::lround(static_cast<double>(depth[i]) * 1000.0)));
  return mm;
}

}  // namespace sar::render
