#include "engine/mapping/frontier.h"

#include <cmath>
#include <limits>

namespace sar::mapping {
namespace {

constexpr int kDx4[4] = {1, -1, 0, 0};
constexpr int kDy4[4] = {0, 0, 1, -1};
constexpr int kUnvisited = -1;
constexpr int kVisited = -2;  // looked at: not a frontier cell, or in a dropped cluster

}  // namespace

FrontierFinder::FrontierFinder(const FrontierParams& params) : params_(params) {}

bool FrontierFinder::is_frontier(const Costmap& map, int x, int y) {
  if (map.at(x, y) != Costmap::kFree) return false;
  for (int k = 0; k < 4; ++k) {
    const int nx = x + kDx4[k], ny = y + kDy4[k];
    if (map.geometry().contains(nx, ny) && map.at(nx, ny) == Costmap::kUnknown) return true;
  }
  return false;
}

const std::vector<Frontier>& FrontierFinder::find(const Costmap& map,
                                                  const Traversable& traversable) {
  geometry_ = map.geometry();
  const GridGeometry& g = geometry_;
  label_.assign(static_cast<std::size_t>(g.cells()), kUnvisited);
  cells_.clear();
  frontiers_.clear();

  for (int y0 = 0; y0 < g.height; ++y0) {
    for (int x0 = 0; x0 < g.width; ++x0) {
      if (label_[static_cast<std::size_t>(g.index(x0, y0))] != kUnvisited) continue;
      if (!is_frontier(map, x0, y0)) {
        label_[static_cast<std::size_t>(g.index(x0, y0))] = kVisited;
        continue;
      }
      // Breadth-first flood of the 8-connected frontier cells from (x0, y0); scratch_ is the queue.
      scratch_.clear();
      scratch_.emplace_back(x0, y0);
      label_[static_cast<std::size_t>(g.index(x0, y0))] = kVisited;
      for (std::size_t head = 0; head < scratch_.size(); ++head) {
        const Eigen::Vector2i c = scratch_[head];
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = c.x() + dx, ny = c.y() + dy;
            if ((dx == 0 && dy == 0) || !g.contains(nx, ny)) continue;
            int& l = label_[static_cast<std::size_t>(g.index(nx, ny))];
            if (l != kUnvisited || !is_frontier(map, nx, ny)) continue;
            l = kVisited;
            scratch_.emplace_back(nx, ny);
          }
        }
      }
      if (static_cast<int>(scratch_.size()) < params_.min_cluster_size) continue;

      Frontier f;
      f.size = static_cast<int>(scratch_.size());
      f.first = static_cast<int>(cells_.size());
      Eigen::Vector2d sum(0.0, 0.0);
      const int index = static_cast<int>(frontiers_.size());
      for (const Eigen::Vector2i& c : scratch_) {
        label_[static_cast<std::size_t>(g.index(c.x(), c.y()))] = index;
        sum += g.cell_center(c.x(), c.y());
        cells_.push_back(c);
      }
      f.centroid = sum / static_cast<double>(f.size);
      choose_goal(map, traversable, f);
      frontiers_.push_back(f);
    }
  }
  return frontiers_;
}

void FrontierFinder::choose_goal(const Costmap& map, const Traversable& traversable,
                                 Frontier& f) const {
  const GridGeometry& g = geometry_;
  const auto ok = [&](int x, int y) {
    return traversable ? traversable(x, y) : map.at(x, y) == Costmap::kFree;
  };
  double best = std::numeric_limits<double>::infinity();
  for (int i = f.first; i < f.first + f.size; ++i) {
    const Eigen::Vector2i c = cells_[static_cast<std::size_t>(i)];
    const double d = (g.cell_center(c.x(), c.y()) - f.centroid).squaredNorm();
    if (d < best && ok(c.x(), c.y())) {
      best = d;
      f.goal = c;
    }
  }
  if (std::isfinite(best)) {
    f.has_goal = true;
    return;
  }
  // No cluster cell is traversable: the traversable cell nearest the centroid, within the radius.
  const double r = params_.goal_search_radius;
  const auto [x_lo, x_hi] = g.columns_between(f.centroid.x() - r, f.centroid.x() + r);
  const auto [y_lo, y_hi] = g.rows_between(f.centroid.y() - r, f.centroid.y() + r);
  for (int y = y_lo; y < y_hi; ++y) {
    for (int x = x_lo; x < x_hi; ++x) {
      const double d = (g.cell_center(x, y) - f.centroid).squaredNorm();
      if (d <= r * r && d < best && ok(x, y)) {
        best = d;
        f.goal = {x, y};
      }
    }
  }
  f.has_goal = std::isfinite(best);
}

int FrontierFinder::cluster_at(int x, int y) const {
  if (!geometry_.contains(x, y) || label_.empty()) return -1;
  const int l = label_[static_cast<std::size_t>(geometry_.index(x, y))];
  return l >= 0 ? l : -1;
}

bool FrontierFinder::frontier_near(const Eigen::Vector2i& c, double radius) const {
  if (label_.empty()) return false;
  const int r = static_cast<int>(std::floor(radius / geometry_.resolution));
  for (int y = c.y() - r; y <= c.y() + r; ++y) {
    for (int x = c.x() - r; x <= c.x() + r; ++x) {
      if ((x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y()) > r * r) continue;
      if (cluster_at(x, y) >= 0) return true;
    }
  }
  return false;
}

}  // namespace sar::mapping
