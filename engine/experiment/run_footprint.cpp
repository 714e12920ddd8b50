#include "engine/experiment/run_footprint.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/core/error.h"
#include "engine/core/resource_limits.h"
#include "engine/core/yaml_reader.h"

namespace sar::experiment {
namespace {

/// A length for a message: whole metres from 100 m, else three significant digits.
std::string metres(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, m >= 100.0 ? "%.0f" : "%.3g", m);
  return buf;
}

}  // namespace

RunFootprint run_footprint(const world::World& world, const Config& config) {
  RunFootprint f;
  const double w = world.bounds.sizes().x(), h = world.bounds.sizes().y();
  const double res = config.mapping.resolution;
  f.map_cells = grid_cells_for(w, h, res);
  // A side beyond 2^62 cells is shown as -1 (over 2^63 cells in all).
  auto side = [&](double extent) {
    const double cells = std::max(1.0, std::ceil(extent / res - 1e-9));
    return cells < 4.6e18 ? static_cast<std::int64_t>(cells) : std::int64_t{-1};
  };
  f.map_width = side(w);
  f.map_height = side(h);
  f.parameters = network_parameters_for(q_network_layers(config.learning));
  const std::int64_t inputs = state_inputs(config.learning);
  const std::int64_t replay = config.learning.replay > 0 ? config.learning.replay_capacity : 0;
  f.replay_bytes = replay * (2 * inputs + 3) * 8;
  f.frame_bytes = std::int64_t{config.kinect.width} * config.kinect.height * (3 + 4 + 1 + 4);
  f.bytes = (f.map_cells < 0 ? 9.2e18 : static_cast<double>(f.map_cells) * kBytesPerMapCell) +
            static_cast<double>(f.parameters) * 3 * 8 + static_cast<double>(f.replay_bytes) +
            static_cast<double>(f.frame_bytes) * 2;
  return f;
}

void check_run_fits(const world::World& world, const Config& config) {
  const RunFootprint f = run_footprint(world, config);
  const std::string where = (world.source.empty() ? world.name : world.source) + " (" +
                            metres(world.bounds.sizes().x()) + " x " +
                            metres(world.bounds.sizes().y()) + " m) at mapping.resolution " +
                            format_number(config.mapping.resolution) + " m" +
                            (config.source.empty() ? "" : " of " + config.source);
  if (f.map_cells < 0 || f.map_cells > kMaxMapCells) {
    const double side = std::sqrt(static_cast<double>(kMaxMapCells)) * config.mapping.resolution;
    auto count = [](std::int64_t n) { return n < 0 ? std::string("over 2^62") : with_commas(n); };
    throw InputError(where + ": the cost-map would be " + count(f.map_width) + " x " +
                     count(f.map_height) + " = " +
                     (f.map_cells < 0 ? std::string("over 2^63") : with_commas(f.map_cells)) +
                     " cells; sar maps at most " + with_commas(kMaxMapCells) + " (about " +
                     metres(side) + " x " + metres(side) +
                     " m at this resolution): use a coarser mapping.resolution or a smaller world");
  }
  const std::uint64_t memory = physical_memory_bytes();
  if (memory > 0 && f.bytes > static_cast<double>(memory))
    throw InputError(where + ": a run would need about " + describe_bytes(f.bytes) + " (cost-map " +
                     describe_bytes(static_cast<double>(f.map_cells) * kBytesPerMapCell) +
                     ", network " + describe_bytes(static_cast<double>(f.parameters) * 24) +
                     "), more than this machine's " + describe_bytes(static_cast<double>(memory)));
}

}  // namespace sar::experiment
