#include "engine/experiment/reward_model.h"

#include <algorithm>

namespace sar::experiment {

Reward RewardModel::evaluate(sim::Action action, const sensors::Observation& before,
                             const sensors::Observation& after,
                             const mapping::ExplorationStep& grid, int new_victims,
                             const CueReading& cue_before, const CueReading& cue_after) const {
  Reward r;
  if (after.bumps.any()) {
    r.collision = config_.bump;
  } else if (action == sim::Action::Forward) {
    const auto& s = before.sectors;
    const double nearest =
        s.empty() ? config_.proximity_distance : *std::min_element(s.begin(), s.end());
    r.collision = nearest < config_.proximity_distance
                      ? config_.proximity_penalty * (1.0 - nearest / config_.proximity_distance)
                      : config_.forward;
  }
  // Rewarded for gains only: a step that moves the grid back over explored space (or toward the
  // world's edge) loses sensing-ring unknown area, and punishing that would punish every forward
  // move near a wall far more than the collision terms do. The state inputs keep the signed deltas.
  r.exploration = config_.exploration *
                  (std::max(0.0, grid.exploring_decrease) + std::max(0.0, grid.sensing_increase));
  if (config_.frontier_progress > 0.0 && cue_before.found && cue_after.found && step_ > 0.0)
    r.exploration += config_.frontier_progress *
                     std::clamp(cue_before.distance - cue_after.distance, 0.0, step_) / step_;
  r.victim = config_.victim * new_victims;
  return r;
}

double RewardModel::collision_only(sim::Action action, const sensors::Observation& before,
                                   const sensors::Observation& after, double proximity) const {
  if (after.bumps.any()) return config_.bump;
  if (action != sim::Action::Forward) return 0.0;
  sensors::sector_means(before.scan, 3, thirds_);
  const bool near = thirds_[0] < proximity || thirds_[1] < proximity || thirds_[2] < proximity;
  return near ? config_.proximity_penalty : config_.forward;
}

}  // namespace sar::experiment
