#pragma once
/// RewardModel: the paper's three reward terms for one step, kept apart for the logs.
///
/// - collision: `bump` when any bumper was pressed during the step; otherwise, for a forward
///   action, `proximity_penalty * (1 - d / proximity_distance)` when the nearest sector mean d of
///   the state the action was chosen in is below proximity_distance, else `forward` (paper
///   §III.III: negative for a collision and for "a move forward action in a state where the
///   proximity variable ... was true", positive for moving forward so it does not just spin).
/// - exploration: `exploration * (max(0, exploring_decrease) + max(0, sensing_increase))`
///   (paper §III.IV: proportional to the decrease of unexplored cells in the exploring ring and
///   the increase in the sensing ring; losses are not punished).
///   With the frontier cue (learning.frontier_cue) and rewards.frontier_progress > 0, the term
///   also pays `frontier_progress * clamp(d_before - d_after, 0, step) / step` where d is the
///   cue's path length to the nearest frontier before and after the step and step is
///   sim.forward_distance: the way to unexplored space, once the space around the robot is
///   explored and the grid's deltas are 0 everywhere. Only gains count: when the frontier the
///   robot was heading for is explored, the next one is farther, and that is no loss.
/// - victim: `victim` for each valid pair discovered for the first time in the episode.
///
/// The tabular learner learns from the paper's collision-only reward instead (collision_only()).

#include <vector>

#include "engine/config/config.h"
#include "engine/experiment/frontier_cue.h"
#include "engine/mapping/exploration_tracker.h"
#include "engine/sensors/observation.h"
#include "engine/sim/action.h"

namespace sar::experiment {

/// One step's reward, by term.
struct Reward {
  double collision = 0.0;
  double exploration = 0.0;
  double victim = 0.0;

  /// The sum the learner sees.
  double total() const { return collision + exploration + victim; }
};

/// Computes the terms from what a step did and saw.
class RewardModel {
 public:
  /// forward_distance: sim.forward_distance, the step the frontier progress is measured in.
  explicit RewardModel(const RewardConfig& config, double forward_distance = 0.5)
      : config_(config), step_(forward_distance) {}

  /// before: the observation the action was chosen on; after: what the step observed;
  /// new_victims: valid pairs discovered for the first time this step; cue_before / cue_after:
  /// the frontier cue's readings on those (not found without the cue).
  Reward evaluate(sim::Action action, const sensors::Observation& before,
                  const sensors::Observation& after, const mapping::ExplorationStep& grid,
                  int new_victims, const CueReading& cue_before = {},
                  const CueReading& cue_after = {}) const;
  /// The paper's reward of its first, tabular learner (§III.III): `bump` for a bump; for a
  /// forward action `proximity_penalty` when a third of the scan before it (right, front, left
  /// sector means) was nearer than `proximity`, else `forward`; 0 for a turn.
  double collision_only(sim::Action action, const sensors::Observation& before,
                        const sensors::Observation& after, double proximity) const;

 private:
  RewardConfig config_;
  double step_;
  mutable std::vector<double> thirds_;  ///< scratch of collision_only()
};

}  // namespace sar::experiment
