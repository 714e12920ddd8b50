#pragma once
/// StateEncoder: the 44 inputs of the Q-network, in the order of docs/architecture.md §6.
///
/// | index | meaning                                                            | scaling        |
/// |-------|--------------------------------------------------------------------|----------------|
/// | 0-2   | bump left, front, right during the step                            | 0 / 1          |
/// | 3-13  | laser sector means, right to left                                  | / range_max    |
/// | 14-21 | exploring ring unexplored fractions (ExplorationGrid order)        | 0-1            |
/// | 22-37 | sensing ring unexplored fractions                                  | 0-1            |
/// | 38-39 | polar coordinates about the world centre                           | r / r_max, θ/π |
/// | 40-41 | exploring-ring decrease, sensing-ring increase of unexplored area  | per cell area  |
/// | 42-43 | feature tag seen: (pair + 1) / n_pairs, else 0; target tag the same | 0-1            |
///
/// r_max is the distance from the centre of the world's bounds to a corner. When several feature
/// (or target) tags are in view, the nearest one is encoded.

#include <Eigen/Core>

#include "engine/config/config.h"
#include "engine/mapping/exploration_tracker.h"
#include "engine/sensors/observation.h"
#include "engine/world/world.h"

namespace sar::experiment {

/// Number of state inputs.
inline constexpr int kStateSize = 44;

/// Turns one step's observation and exploration grid into the network's input vector.
class StateEncoder {
 public:
  /// Scales from the world's bounds and pair count.
  StateEncoder(const world::World& world, const Config& config);

  /// Fills state (resized to kStateSize once).
  void encode(const sensors::Observation& obs, const mapping::ExplorationStep& grid,
              Eigen::VectorXd& state) const;

 private:
  double range_max_;
  Eigen::Vector2d centre_;
  double r_max_;
  int pairs_;
  int sectors_;
};

}  // namespace sar::experiment
