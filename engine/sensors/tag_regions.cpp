#include "engine/sensors/tag_regions.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/world/ray_cast.h"

namespace sar::sensors {
namespace {

/// Nearest the camera may be to a corner before the projection of a box is not to be trusted.
constexpr double kNearZ = 0.02;
/// How far before a tag a ray's hit must be to hide it, m (tags sit 1 mm proud of their face).
constexpr double kOcclusionMargin = 0.01;

int floor_to(int v, int step) {
  return v >= 0 ? v / step * step : -((-v + step - 1) / step) * step;
}
int ceil_to(int v, int step) { return floor_to(v + step - 1, step); }

/// Whether one obstacle at least as tall as the camera and the tag hides all of the tag from the
/// camera: the floor-plane rays to both ends of its printed square both meet that obstacle before
/// the tag. Then every ray in between does too (the obstacle is convex: the chord between the two
/// hits cuts the triangle of camera and tag), so no pixel of the tag is in view. Tags hidden by
/// several obstacles together are kept (a superset is what the regions promise).
bool hidden_behind_one_obstacle(const world::World& world, const Eigen::Vector3d& eye,
                                const world::Tag& tag) {
  const double top = std::max(eye.z(), tag.center.z() + 0.5 * tag.size);
  int hider = -1;
  for (const double side : {-0.5, 0.5}) {
    const Eigen::Vector2d end = tag.center.head<2>() + side * tag.size * tag.right;
    const Eigen::Vector2d delta = end - eye.head<2>();
    const double dist = delta.norm();
    if (!(dist > kNearZ)) return false;
    const auto hit = world::cast_ray(world, eye.head<2>(), delta / dist, dist);
    // A hit at the tag's own face (or a hair before it) is no occlusion.
    if (!hit || hit->distance >= dist - kOcclusionMargin) return false;
    if (world.obstacles[static_cast<std::size_t>(hit->obstacle)].height < top) return false;
    if (hider >= 0 && hit->obstacle != hider) return false;
    hider = hit->obstacle;
  }
  return true;
}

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
    if (hidden_behind_one_obstacle(world, eye, tag)) continue;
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
