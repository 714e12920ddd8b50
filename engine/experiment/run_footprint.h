#pragma once
/// RunFootprint: what one run in a world under a config will hold in memory, computed before
/// anything is allocated, so that a world or config that cannot fit is refused at once with the
/// number (docs/guarantees.md).

#include <cstdint>
#include <string>

#include "engine/config/config.h"
#include "engine/world/world.h"

namespace sar::experiment {

/// The sizes that grow with the inputs.
struct RunFootprint {
  std::int64_t map_width = 0;     ///< cost-map cells along x
  std::int64_t map_height = 0;    ///< ... along y
  std::int64_t map_cells = 0;     ///< their product (-1: beyond 63 bits)
  std::int64_t parameters = 0;    ///< Q-network weights and biases
  std::int64_t replay_bytes = 0;  ///< the replay buffer when full
  std::int64_t frame_bytes = 0;   ///< one Kinect frame (RGB, depth, grey) and its read-back
  double bytes = 0.0;             ///< all of it, about
};

/// The footprint of a run in `world` under `config`.
RunFootprint run_footprint(const world::World& world, const Config& config);

/// Throws sar::InputError naming the world and the config when the cost-map would exceed
/// kMaxMapCells, or the run would need more memory than the machine has; the message gives the
/// numbers and what to change.
void check_run_fits(const world::World& world, const Config& config);

}  // namespace sar::experiment
