#include "engine/sim/contact_geometry.h"

#include <algorithm>
#include <cmath>

namespace sar::sim {

Rect2 Rect2::make(double cx, double cy, double sx, double sy, double yaw) {
  Rect2 r;
  r.cx = cx;
  r.cy = cy;
  r.cos_yaw = std::cos(yaw);
  r.sin_yaw = std::sin(yaw);
  r.hx = 0.5 * sx;
  r.hy = 0.5 * sy;
  r.reach = std::hypot(r.hx, r.hy);
  return r;
}

Penetration disc_rect_penetration(const Rect2& rect, double x, double y, double r) {
  Penetration out;
  const double dx = x - rect.cx, dy = y - rect.cy;
  if (dx * dx + dy * dy >= (rect.reach + r) * (rect.reach + r)) return out;

  // The centre in the rectangle's frame.
  const double lx = rect.cos_yaw * dx + rect.sin_yaw * dy;
  const double ly = -rect.sin_yaw * dx + rect.cos_yaw * dy;
  const double qx = std::clamp(lx, -rect.hx, rect.hx);
  const double qy = std::clamp(ly, -rect.hy, rect.hy);
  double nlx = lx - qx, nly = ly - qy;
  const double dist2 = nlx * nlx + nly * nly;
  double bx = qx, by = qy;  // contact point on the boundary, local frame

  if (dist2 > 0.0) {
    if (dist2 >= r * r) return out;
    const double dist = std::sqrt(dist2);
    nlx /= dist;
    nly /= dist;
    out.depth = r - dist;
  } else {
    // Centre inside (or on the boundary): leave through the nearest face.
    const double to_x = rect.hx - std::abs(lx), to_y = rect.hy - std::abs(ly);
    if (to_x <= to_y) {
      nlx = lx >= 0.0 ? 1.0 : -1.0;
      nly = 0.0;
      bx = nlx * rect.hx;
      out.depth = r + to_x;
    } else {
      nlx = 0.0;
      nly = ly >= 0.0 ? 1.0 : -1.0;
      by = nly * rect.hy;
      out.depth = r + to_y;
    }
  }
  out.hit = true;
  out.nx = rect.cos_yaw * nlx - rect.sin_yaw * nly;
  out.ny = rect.sin_yaw * nlx + rect.cos_yaw * nly;
  out.px = rect.cx + rect.cos_yaw * bx - rect.sin_yaw * by;
  out.py = rect.cy + rect.sin_yaw * bx + rect.cos_yaw * by;
  return out;
}

}  // namespace sar::sim
