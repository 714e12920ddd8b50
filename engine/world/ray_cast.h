#pragma once
/// Ray casting: exact 2D rays against the world's obstacles (oriented rectangles on the floor).
///
/// Obstacles are treated as infinitely tall prisms (every obstacle of the paper room is 1 m high,
/// above the Kinect and every tag), so a ray in the floor plane is a ray at any height. A ray
/// that starts inside an obstacle hits it at distance 0; one that starts on an obstacle's border
/// hits it at 0 when it points inward and passes it when it points outward; a ray that grazes
/// a face exactly counts as a hit. Neither function allocates.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/world/world.h"

namespace sar::world {

/// The nearest obstacle along a ray.
struct RayHit {
  double distance = 0.0;  ///< metres from the origin along the unit direction
  int obstacle = -1;      ///< index into World::obstacles
};

/// Nearest obstacle hit by the ray origin + t * unit_dir, 0 <= t <= max_range, or nullopt.
std::optional<RayHit> cast_ray(const World& world, const Eigen::Vector2d& origin,
                               const Eigen::Vector2d& unit_dir, double max_range);

/// The same ray cast with each obstacle's frame precomputed once (no trigonometry per ray), for
/// scans that cast hundreds of rays into one world. It copies the frames: rebuild it when the
/// world's obstacles change.
class RayCaster {
 public:
  /// Precomputes the obstacle frames of world.
  explicit RayCaster(const World& world);
  /// Nearest obstacle hit by the ray origin + t * unit_dir, 0 <= t <= max_range, or nullopt.
  std::optional<RayHit> cast(const Eigen::Vector2d& origin, const Eigen::Vector2d& unit_dir,
                             double max_range) const;

 private:
  /// One obstacle: centre, local x axis (cos yaw, sin yaw) and half extents.
  struct Box {
    Eigen::Vector2d center;
    Eigen::Vector2d axis;
    Eigen::Vector2d half;
  };
  std::vector<Box> boxes_;
};

}  // namespace sar::world
