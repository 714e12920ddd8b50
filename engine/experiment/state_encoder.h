#pragma once
/// StateEncoder: the inputs of the Q-network, in the order of docs/architecture.md §6.
///
/// | index | meaning                                                            | scaling        |
/// |-------|--------------------------------------------------------------------|----------------|
/// | 0-2   | bump left, front, right during the step                            | 0 / 1          |
/// | 3-13  | laser sector means, right to left                                  | / range_max    |
/// | 14-21 | exploring ring unexplored fractions (ExplorationGrid order)        | 0-1            |
/// | 22-37 | sensing ring unexplored fractions                                  | 0-1            |
/// | 38-39 | polar coordinates about the world centre                           | r / r_max, θ/π |
/// | 40-41 | exploring-ring decrease, sensing-ring increase of unexplored area  | per cell area  |
/// | 42-51 | learning.tag_inputs "onehot" (the default): one slot per pair      | 0, 0.5, 1      |
/// |       | (pair index mod 10): 1 for the nearest pair in view (both tags in  |                |
/// |       | one frame), else 0.5 for the pair of the nearest tag seen          |                |
/// | 42-43 | "index" (the paper's 44 inputs): feature tag seen: (pair + 1) /    | 0-1            |
/// |       | n_pairs of the nearest, else 0; target tag the same                |                |
/// | +0-2  | learning.frontier_cue only, after the tag inputs: sin and cos of   | -1-1, 0-1      |
/// |       | the bearing to the nearest frontier's path, its path length        |                |
/// |       | (FrontierCue::inputs, experiment/frontier_cue.h)                   |                |
///
/// "none" is the onehot layout with every slot held at 0: the blind ablation. r_max is the
/// distance from the centre of the world's bounds to a corner. Why onehot: docs/architecture.md
/// §11 (measured: the victim output cannot learn an arbitrary set of valid pairs from one number
/// per role).

#include <Eigen/Core>

#include "engine/config/config.h"
#include "engine/experiment/frontier_cue.h"
#include "engine/mapping/exploration_tracker.h"
#include "engine/sensors/observation.h"
#include "engine/world/world.h"

namespace sar::experiment {

/// Inputs before the tag inputs.
inline constexpr int kUntaggedInputs = 42;
/// Pair slots of tag_inputs "onehot" and "none": inputs 42 .. 42 + kPairSlots - 1, one per pair
/// (index mod kPairSlots: a world with more pairs shares slots). The state's length is
/// state_inputs(config.learning) (engine/config/config.h).
inline constexpr int kPairSlots = 10;

/// Turns one step's observation and exploration grid into the network's input vector.
class StateEncoder {
 public:
  /// Scales from the world's bounds and pair count.
  StateEncoder(const world::World& world, const Config& config);

  /// Fills state (resized to state_inputs(config.learning) once); cue is read only when the
  /// config has learning.frontier_cue.
  void encode(const sensors::Observation& obs, const mapping::ExplorationStep& grid,
              Eigen::VectorXd& state, const CueReading& cue = {}) const;
  /// The config has learning.frontier_cue: encode() wants a reading.
  bool wants_cue() const { return cue_; }
  /// The cue's settings under this config.
  const CueParams& cue_params() const { return cue_params_; }

 private:
  double range_max_;
  Eigen::Vector2d centre_;
  double r_max_;
  int pairs_;
  int sectors_;
  enum class TagInputs { Index, OneHot, None } tag_inputs_;
  bool cue_;
  CueParams cue_params_;
  int size_;
};

}  // namespace sar::experiment
