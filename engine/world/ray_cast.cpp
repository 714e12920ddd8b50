#include "engine/world/ray_cast.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace sar::world {
namespace {

/// Entry distance of the ray into one oriented box, or a negative number when it misses.
/// Slab test in the box's frame: origin o and direction d expressed along the box axes, the
/// ray's parameter interval is clipped by each pair of faces; the box is hit when the interval
/// left, [t_in, t_out], reaches past the origin (t_out > 0; a single touched corner counts).
double slab_entry(const Eigen::Vector2d& center, const Eigen::Vector2d& axis,
                  const Eigen::Vector2d& half, const Eigen::Vector2d& origin,
                  const Eigen::Vector2d& dir) {
  const Eigen::Vector2d rel = origin - center;
  // Local coordinates: x along axis, y along axis rotated by +90 degrees.
  const double o[2] = {rel.x() * axis.x() + rel.y() * axis.y(),
                       -rel.x() * axis.y() + rel.y() * axis.x()};
  const double d[2] = {dir.x() * axis.x() + dir.y() * axis.y(),
                       -dir.x() * axis.y() + dir.y() * axis.x()};
  const double h[2] = {half.x(), half.y()};
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    if (d[i] == 0.0) {
      // Parallel to this slab: inside it for every t, or never.
      if (std::abs(o[i]) > h[i]) return -1.0;
      continue;
    }
    const double inv = 1.0 / d[i];
    double t0 = (-h[i] - o[i]) * inv;
    double t1 = (h[i] - o[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  const double entry = std::max(t_in, 0.0);
  if (t_out < entry || t_out <= 0.0) return -1.0;
  return entry;
}

/// Folds one box's entry distance into the running nearest hit.
void keep_nearest(double entry, int index, double max_range, std::optional<RayHit>& best) {
  if (entry < 0.0 || entry > max_range) return;
  if (!best || entry < best->distance) best = RayHit{entry, index};
}

}  // namespace

std::optional<RayHit> cast_ray(const World& world, const Eigen::Vector2d& origin,
                               const Eigen::Vector2d& unit_dir, double max_range) {
  assert(std::abs(unit_dir.squaredNorm() - 1.0) < 1e-6);
  std::optional<RayHit> best;
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const Obstacle& o = world.obstacles[i];
    // Most obstacles are axis-aligned: skip the trigonometry for them.
    const Eigen::Vector2d axis = o.yaw == 0.0 ? Eigen::Vector2d(1.0, 0.0)
                                              : Eigen::Vector2d(std::cos(o.yaw), std::sin(o.yaw));
    keep_nearest(slab_entry(o.center, axis, 0.5 * o.size, origin, unit_dir), static_cast<int>(i),
                 max_range, best);
  }
  return best;
}

RayCaster::RayCaster(const World& world) {
  boxes_.reserve(world.obstacles.size());
  for (const Obstacle& o : world.obstacles)
    boxes_.push_back({o.center, {std::cos(o.yaw), std::sin(o.yaw)}, 0.5 * o.size});
}

std::optional<RayHit> RayCaster::cast(const Eigen::Vector2d& origin,
                                      const Eigen::Vector2d& unit_dir, double max_range) const {
  assert(std::abs(unit_dir.squaredNorm() - 1.0) < 1e-6);
  std::optional<RayHit> best;
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const Box& b = boxes_[i];
    keep_nearest(slab_entry(b.center, b.axis, b.half, origin, unit_dir), static_cast<int>(i),
                 max_range, best);
  }
  return best;
}

}  // namespace sar::world
