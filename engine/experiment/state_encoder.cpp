#include "engine/experiment/state_encoder.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace sar::experiment {
namespace {

/// (pair + 1) / n_pairs for the nearest seen tag of the role, 0 when none.
double tag_input(const sensors::Observation& obs, world::TagRole role, int pairs) {
  double best = std::numeric_limits<double>::infinity();
  int pair = -1;
  for (const auto& t : obs.tags)
    if (t.role == role && t.pair >= 0 && t.distance < best) {
      best = t.distance;
      pair = t.pair;
    }
  return pair >= 0 && pairs > 0 ? static_cast<double>(pair + 1) / pairs : 0.0;
}

}  // namespace

StateEncoder::StateEncoder(const world::World& world, const Config& config)
    : range_max_(config.scan.range_max),
      centre_(world.bounds.center()),
      r_max_(0.5 * world.bounds.sizes().norm()),
      pairs_(static_cast<int>(world.pairs.size())),
      sectors_(config.scan.sectors) {}

void StateEncoder::encode(const sensors::Observation& obs, const mapping::ExplorationStep& grid,
                          Eigen::VectorXd& s) const {
  assert(sectors_ == 11 && "the state layout has 11 sector inputs");
  if (s.size() != kStateSize) s.resize(kStateSize);
  int i = 0;
  s[i++] = obs.bumps.left ? 1.0 : 0.0;
  s[i++] = obs.bumps.front ? 1.0 : 0.0;
  s[i++] = obs.bumps.right ? 1.0 : 0.0;
  for (int k = 0; k < 11; ++k) {
    const double m = k < static_cast<int>(obs.sectors.size())
                         ? obs.sectors[static_cast<std::size_t>(k)]
                         : range_max_;
    s[i++] = m / range_max_;
  }
  for (double f : grid.state.exploring) s[i++] = f;
  for (double f : grid.state.sensing) s[i++] = f;
  const Eigen::Vector2d d = obs.pose.position() - centre_;
  s[i++] = d.norm() / r_max_;
  s[i++] = std::atan2(d.y(), d.x()) / kPi;
  s[i++] = grid.exploring_decrease;
  s[i++] = grid.sensing_increase;
  s[i++] = tag_input(obs, world::TagRole::Feature, pairs_);
  s[i++] = tag_input(obs, world::TagRole::Target, pairs_);
  assert(i == kStateSize);
}

}  // namespace sar::experiment
