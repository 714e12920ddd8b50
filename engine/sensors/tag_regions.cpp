#include "engine/sensors/tag_regions.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sar::sensors {
namespace {

/// Nearest the camera may be to a corner before the projection of a box is not to be trusted.
constexpr double kNearZ = 0.02;

int floor_to(int v, int step) {
  return v >= 0 ? v / step * step : -((-v + step - 1) / step) * step;
}
int ceil_to(int v, int step) { return floor_to(v + step - 1, step); }

}  // namespace

void tag_regions(const CameraModel& camera, const Pose2& base, const world::World& world,
                 const TagRegionParams& params, TagRegions& out) {
  out.full_frame = false;
  out.regions.clear();
  const Intrinsics& in = camera.intrinsics;
  const Eigen::Isometry3d world_from_optical = camera.world_from_optical(base);
  const Eigen::Isometry3d optical_from_world = world_from_optical.inverse();
  const Eigen::Vector3d eye = world_from_optical.translation();
  const double reach = params.max_distance + params.range_margin;
  const int align = std::max(1, params.align);
  for (const world::Tag& tag : world.tags) {
    const Eigen::Vector2d to_eye = eye.head<2>() - tag.center.head<2>();
    if (tag.normal.dot(to_eye) <= 0.0) continue;  // seen from behind or edge-on: no decode
    if ((eye - tag.center).norm() > reach) continue;
    double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
    const auto extend = [&](const Eigen::Vector3d& p) {
      const double u = in.fx * p.x() / p.z() + in.cx, v = in.fy * p.y() / p.z() + in.cy;
      u0 = std::min(u0, u);
      v0 = std::min(v0, v);
      u1 = std::max(u1, u);
      v1 = std::max(v1, v);
    };
    std::array<Eigen::Vector3d, 4> p;
    int in_front = 0;
    const std::array<Eigen::Vector3d, 4> corners = tag.corners();
    for (std::size_t k = 0; k < 4; ++k) {
      p[k] = optical_from_world * corners[k];
      in_front += p[k].z() > kNearZ;
    }
    if (in_front == 0) continue;  // wholly behind the camera
    if (in_front == 4) {
      for (const Eigen::Vector3d& q : p) extend(q);
    } else {
      // Straddles the camera plane: the box of the part in front of it (the quad clipped to
      // z >= kNearZ, Sutherland-Hodgman), cut to the frame and its least padding, since that
      // part reaches far outside the frame.
      for (std::size_t k = 0; k < 4; ++k) {
        const Eigen::Vector3d& a = p[k];
        const Eigen::Vector3d& b = p[(k + 1) % 4];
        if (a.z() > kNearZ) extend(a);
        if ((a.z() > kNearZ) != (b.z() > kNearZ))
          extend(a + (kNearZ - a.z()) / (b.z() - a.z()) * (b - a));
      }
      u0 = std::max(u0, -static_cast<double>(params.min_pad));
      v0 = std::max(v0, -static_cast<double>(params.min_pad));
      u1 = std::min(u1, static_cast<double>(in.width + params.min_pad));
      v1 = std::min(v1, static_cast<double>(in.height + params.min_pad));
      if (u1 < u0 || v1 < v0) continue;
    }
    if (u1 < -params.min_pad || v1 < -params.min_pad || u0 > in.width + params.min_pad ||
        v0 > in.height + params.min_pad)
      continue;  // outside the frame, even padded
    const double pad =
        std::max<double>(params.min_pad, params.pad_fraction * std::max(u1 - u0, v1 - v0));
    PixelRect r;
    r.x0 = std::max(0, floor_to(static_cast<int>(std::floor(u0 - pad)), align));
    r.y0 = std::max(0, floor_to(static_cast<int>(std::floor(v0 - pad)), align));
    r.x1 = std::min(in.width, ceil_to(static_cast<int>(std::ceil(u1 + pad)) + 1, align));
    r.y1 = std::min(in.height, ceil_to(static_cast<int>(std::ceil(v1 + pad)) + 1, align));
    if (r.width() <= 0 || r.height() <= 0) continue;
    out.regions.push_back(r);
  }
  // Merge overlapping regions into their bounding boxes until none overlap.
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < out.regions.size() && !merged; ++i)
      for (std::size_t k = i + 1; k < out.regions.size(); ++k) {
        PixelRect& a = out.regions[i];
        const PixelRect& b = out.regions[k];
        if (!a.overlaps(b)) continue;
        a = {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1),
             std::max(a.y1, b.y1)};
        out.regions.erase(out.regions.begin() + static_cast<std::ptrdiff_t>(k));
        merged = true;
        break;
      }
  }
  long area = 0;
  for (const PixelRect& r : out.regions) area += r.area();
  if (area > params.full_frame_fraction * in.width * in.height) {
    out.full_frame = true;
    out.regions.clear();
  }
}

}  // namespace sar::sensors
