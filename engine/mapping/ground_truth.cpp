#include "engine/mapping/ground_truth.h"

#include <algorithm>
#include <cassert>

namespace sar::mapping {

GroundTruth::GroundTruth(const world::World& world, const GridGeometry& geometry)
    : geometry_(geometry), free_(static_cast<std::size_t>(geometry.cells()), 0) {
  // Open cells: centre inside the bounds and outside every obstacle.
  const int w = geometry_.width;
  const int h = geometry_.height;
  std::vector<std::uint8_t> open(free_.size(), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector2d c = geometry_.cell_center(x, y);
      open[static_cast<std::size_t>(geometry_.index(x, y))] =
          world.bounds.contains(c) && !world.blocked(c, 0.0);
    }
  }

  // 4-connected flood fill from the start cell through open cells.
  const auto start = geometry_.world_to_cell(world.start.position());
  if (!start || !open[static_cast<std::size_t>(geometry_.index(start->x(), start->y()))]) return;
  std::vector<int> stack{geometry_.index(start->x(), start->y())};
  free_[static_cast<std::size_t>(stack.back())] = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int x = i % w;
    const int y = i / w;
    const auto visit = [&](int nx, int ny) {
      if (!geometry_.contains(nx, ny)) return;
      const auto j = static_cast<std::size_t>(geometry_.index(nx, ny));
      if (!open[j] || free_[j]) return;
      free_[j] = 1;
      stack.push_back(static_cast<int>(j));
    };
    visit(x + 1, y);
    visit(x - 1, y);
    visit(x, y + 1);
    visit(x, y - 1);
  }
  free_cells_ = static_cast<int>(std::count(free_.begin(), free_.end(), 1));
}

GroundTruth::GroundTruth(const world::World& world, const Costmap& map)
    : GroundTruth(world, map.geometry()) {}

bool GroundTruth::is_free(int x, int y) const {
  assert(geometry_.contains(x, y));
  return free_[static_cast<std::size_t>(geometry_.index(x, y))] != 0;
}

double GroundTruth::free_area() const {
  return free_cells() * geometry_.resolution * geometry_.resolution;
}

int GroundTruth::known_free_cells(const Costmap& map) const {
  assert(map.geometry() == geometry_);
  const std::vector<int>& changes = map.changes();
  if (count_.epoch != map.epoch() || count_.seen > changes.size()) {
    count_.known = count_known_free_cells(map);
    count_.epoch = map.epoch();
    count_.seen = changes.size();
    return count_.known;
  }
  const std::uint8_t* free = free_.data();
  int known = count_.known;
  for (std::size_t k = count_.seen; k < changes.size(); ++k) {
    const int c = changes[k];
    if (c >= 0)
      known += free[c];
    else
      known -= free[~c];
  }
  count_.known = known;
  count_.seen = changes.size();
  return known;
}

int GroundTruth::count_known_free_cells(const Costmap& map) const {
  assert(map.geometry() == geometry_);
  // A branch-free pass over both grids (the compiler vectorises it): a few µs for the paper room.
  const std::uint8_t* cells = map.data();
  const std::uint8_t* free = free_.data();
  const int n = geometry_.cells();
  int known = 0;
  for (int i = 0; i < n; ++i) known += free[i] & (cells[i] != Costmap::kUnknown);
  return known;
}

double GroundTruth::coverage(const Costmap& map) const {
  if (free_cells_ == 0) return 0.0;
  return static_cast<double>(known_free_cells(map)) / free_cells();
}

}  // namespace sar::mapping
