#pragma once
/// The sizes sar refuses before it allocates (docs/guarantees.md): beyond them an input
/// would run for minutes and then fail with std::bad_alloc, or could never fit the machine.

#include <cstdint>
#include <string>
#include <vector>

namespace sar {

/// Cells of one map grid (the cost-map and the grids that share its cells): 2^25, a square of
/// 5792 cells, about 290 x 290 m at the default 5 cm.
inline constexpr std::int64_t kMaxMapCells = std::int64_t{1} << 25;
/// Bytes a run keeps per map cell, over all its grids: the cost-map, the ground truth, the
/// exploration tracker's copy, the frontier labels and the path planner's five arrays.
inline constexpr std::int64_t kBytesPerMapCell = 40;
/// Weights and biases of the Q-network: 2^25 (with momentum and gradient, 800 MB of doubles).
inline constexpr std::int64_t kMaxNetworkParameters = std::int64_t{1} << 25;
/// Runs one experiment may plan.
inline constexpr std::int64_t kMaxPlannedRuns = 1000000;

/// Cells of a grid of `resolution` over a w x h m box (each side rounded up), or -1 when that
/// number does not fit in 63 bits.
std::int64_t grid_cells_for(double width, double height, double resolution);
/// Parameters of a network with these layer sizes (inputs, hidden..., outputs), or -1 when a
/// size is not positive or the count overflows.
std::int64_t network_parameters_for(const std::vector<int>& layers);

/// The machine's physical memory in bytes (0 when it cannot be read).
std::uint64_t physical_memory_bytes();

/// 1234567 as "1,234,567".
std::string with_commas(std::int64_t n);
/// A size in bytes as "812 MiB" or "3.4 GiB".
std::string describe_bytes(double bytes);

}  // namespace sar
