#include "tests/support/poses.h"

#include <numbers>
#include <random>

namespace sar::test {

std::vector<Pose2> free_poses(const world::World& world, int n, double clearance,
                              std::uint32_t seed) {
  std::mt19937 rng(seed);
  const Eigen::Vector2d lo = world.bounds.min(), hi = world.bounds.max();
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  std::uniform_real_distribution<double> uyaw(-std::numbers::pi, std::numbers::pi);
  std::vector<Pose2> poses;
  while (static_cast<int>(poses.size()) < n) {
    const Pose2 p{ux(rng), uy(rng), uyaw(rng)};
    if (!world.blocked(p.position(), clearance)) poses.push_back(p);
  }
  return poses;
}

}  // namespace sar::test
