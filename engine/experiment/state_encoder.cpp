#include "engine/experiment/state_encoder.h"

#include <algorithm>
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

/// The pair the inputs describe: the nearest pair in view (sensors::nearest_pair), else the pair
/// of the nearest tag seen; -1 when no tag of a pair was seen. `complete` says which.
int described_pair(const sensors::Observation& obs, bool& complete) {
  const int pair = sensors::nearest_pair(obs);
  complete = pair >= 0;
  if (complete) return pair;
  double best = std::numeric_limits<double>::infinity();
  int nearest = -1;
  for (const auto& t : obs.tags)
    if (t.pair >= 0 && t.distance < best) {
      best = t.distance;
      nearest = t.pair;
    }
  return nearest;
}

}  // namespace

static_assert(kUntaggedInputs + kPairSlots == 52, "state_inputs() gives the onehot layout 52");

StateEncoder::StateEncoder(const world::World& world, const Config& config)
    : range_max_(config.scan.range_max),
      centre_(world.bounds.center()),
      r_max_(0.5 * world.bounds.sizes().norm()),
      pairs_(static_cast<int>(world.pairs.size())),
      sectors_(config.scan.sectors),
      tag_inputs_(config.learning.tag_inputs == "index"  ? TagInputs::Index
                  : config.learning.tag_inputs == "none" ? TagInputs::None
                                                         : TagInputs::OneHot),
      cue_(config.learning.frontier_cue),
      size_(state_inputs(config.learning)) {
  cue_params_.robot_radius = config.robot.radius;
}

void StateEncoder::encode(const sensors::Observation& obs, const mapping::ExplorationStep& grid,
                          Eigen::VectorXd& s, const CueReading& cue) const {
  assert(sectors_ == 11 && "the state layout has 11 sector inputs");
  if (s.size() != size_) s.resize(size_);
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
  if (tag_inputs_ == TagInputs::Index) {
    s[i++] = tag_input(obs, world::TagRole::Feature, pairs_);
    s[i++] = tag_input(obs, world::TagRole::Target, pairs_);
  } else {
    for (int k = 0; k < kPairSlots; ++k) s[i + k] = 0.0;
    bool complete = false;
    const int pair = tag_inputs_ == TagInputs::OneHot ? described_pair(obs, complete) : -1;
    if (pair >= 0) s[i + pair % kPairSlots] = complete ? 1.0 : 0.5;
    i += kPairSlots;
  }
  if (cue_)
    for (const double v : FrontierCue::inputs(cue, cue_params_)) s[i++] = v;
  assert(i == size_);
}

}  // namespace sar::experiment
