#pragma once
/// Reproducible robot poses in a world's free space, for tests that sweep many viewpoints.

#include <cstdint>
#include <vector>

#include "engine/core/pose2.h"
#include "engine/world/world.h"

namespace sar::test {

/// n poses drawn uniformly (fixed seed) inside the world's bounds, at least `clearance` from
/// every obstacle, with uniform yaw.
std::vector<Pose2> free_poses(const world::World& world, int n, double clearance,
                              std::uint32_t seed = 7);

}  // namespace sar::test
